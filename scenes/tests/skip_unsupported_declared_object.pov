// An object declared from an object left out under --skip-unsupported is left out in turn,
// with a warning, where it is used (the fuzzer found the parser dereferencing the empty
// declaration).
// args: --skip-unsupported
// expect warning: 'Thing' was left out (unsupported), and so is this object
// expect: len(objects) = 1
#version 3.7;
#macro Turn_Me(Stuff, Degrees, Axis)
    #declare Stuff = object { iff Stuff rotate Axis * Degrees }
#end
#declare Thing = cone { 0, 1/2, y, 0 }
Turn_Me(Thing, -90, x)
object { Thing }
sphere { 0, 1 }
