// POV-Ray's built-in fonts (text { internal N ... }) are not available in pencil.
// expect error: error_text_internal_font.pov:6:8: text with an internal font
#version 3.7;
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
text { internal 1 "abc" 1, 0 }
