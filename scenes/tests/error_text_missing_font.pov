// A font file that cannot be found stops the parse at its name (POV-Ray: "Cannot open font file").
// expect error: error_text_missing_font.pov:6:12: cannot find the font file "no-such-font.ttf" to read
#version 3.7;
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
text { ttf "no-such-font.ttf" "abc" 1, 0 }
