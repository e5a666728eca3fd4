// A file that is not a TrueType font is a located error, not a crash (here a scene file).
// expect error: error_text_not_a_font.pov:6:12: TrueType font file
#version 3.7;
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
text { ttf "error_text_not_a_font.pov" "abc" 1, 0 }
