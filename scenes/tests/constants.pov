// Built-in constants (image_width/height are in constants_image_size.pov).
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 3), "\n") #end
V3(x) V3(y) V3(z)
#debug concat("@@", vstr(2, u, ",", 0, 3), " ", vstr(2, v, ",", 0, 3), "\n")
#debug concat("@@", vstr(4, t, ",", 0, 3), "\n")
P(pi)
P(true) P(false) P(on) P(off) P(yes) P(no)
P(clock)
P(clock_on)
P(version)
