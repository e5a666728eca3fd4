// A macro that redeclares a by-reference parameter with an object value and no ';', so the
// value ends right at the macro's #end (distribution scene language/macros/macro2.pov does this).
// The caller's identifier must be the one that changes.
// expect: objects[0].transform[1][2] = 1
// expect: objects[0].transform[2][1] = -1
#version 3.7;
#macro Turn_Me(Stuff, Degrees, Axis)
    #declare Stuff = object {iff Stuff rotate Axis * Degrees }
#end
#declare Thing = cone { 0, 1/2, y, 0 }
Turn_Me(Thing, -90, x)
object { Thing }
