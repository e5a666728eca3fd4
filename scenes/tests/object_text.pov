// text { ttf "font", "string", depth, <offset> } reads the font from POV-Ray's include folder
// (".ttf" is added where the name has none) and makes one glyph per character.
// expect: objects[0].type = "text"
// expect: objects[0].string = "Hi there"
// expect: objects[0].depth = 0.25
// expect: objects[0].glyphs = 8
// expect: objects[1].glyphs = 0
#version 3.7;
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
text { ttf "timrom.ttf", "Hi there", 0.25, <0.1, 0, 0> pigment { rgb 1 } }
text { ttf "cyrvetic" "" 1 0 pigment { rgb 1 } }
