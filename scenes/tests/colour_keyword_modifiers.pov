// Component modifiers after an rgb-style colour keyword, as after "color": POV-Ray's
// Parse_Colour takes them (pencil stopped at the modifier).
// expect debug-matches-povray
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Q = rgb <1, 2, 3> transmit 0.5;
#debug concat("@@", vstr(5, Q, ",", 0, 6), "\n")
#declare R = rgbf <0.1, 0.2, 0.3, 0.4> red 0.9 transmit 0.25;
#debug concat("@@", vstr(5, R, ",", 0, 6), "\n")
#macro Show(C) #debug concat("@@", vstr(5, C, ",", 0, 6), "\n") #end
Show(rgb <1, 2, 3> filter 0.5)
Show(rgb 0.5 green 0.1)
camera { location <0, 1, -3> look_at 0 }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> transmit 0.3 } }
