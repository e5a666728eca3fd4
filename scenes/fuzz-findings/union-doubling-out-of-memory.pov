// memory/time blow-up: object { O } deep-copies (cloneNode), so doubling a union 40 times needs 2^40 nodes; ends after ~25 s with "pencil: out of memory" (no FILE:LINE:COL) under a 4 GB limit
#declare O = sphere { 0, 1 }
#for (I, 1, 40)
#declare O = union { object { O } object { O } }
#end
