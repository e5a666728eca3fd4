// hang: each #declare O = union { object { O } } deep-copies the whole tree (cloneNode), quadratic; >30 s in a release build
#declare O = sphere { 0, 1 }
#for (I, 1, 20000)
#declare O = union { object { O } }
#end
object { O }
