// -w320 -h240
// image_width/image_height come from the render size; pencil takes it from
// the header comment on the first line.
// expect: settings.header_width = 320
// expect: settings.header_height = 240
// expect debug: 320 240
#version 3.7;
#debug concat(str(image_width, 0, 0), " ", str(image_height, 0, 0), "\n")
