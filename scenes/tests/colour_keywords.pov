// Colour expressions: rgb/rgbf/rgbt/rgbft, colour keywords, component modifiers.
// expect debug-matches-povray
#version 3.7;
#macro C(V) #debug concat("@@", vstr(5, V, ",", 0, 6), "\n") #end
C(rgb <0.1, 0.2, 0.3>)
C(rgbf <0.1, 0.2, 0.3, 0.4>)
C(rgbt <0.1, 0.2, 0.3, 0.4>)
C(rgbft <0.1, 0.2, 0.3, 0.4, 0.5>)
C(rgb 0.5)
C(color red 1 green 0.5)
C(colour rgb <1, 0, 0> green 1)
C(color rgb 1 filter 0.5 transmit 0.25)
C(color blue 0.75)
C(color rgbf <1, 1, 1, 0.5> transmit 0.2)
C(rgb <1, 0.5, 0> * 0.5)
#declare Base = color rgb <0.2, 0.4, 0.6>;
C(color Base red 0.9)
C(color Base filter 0.3)
C(Base * 2)
