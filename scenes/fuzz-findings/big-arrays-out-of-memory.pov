// memory exhaustion: each array[1e7] takes about 550 MB and 2.5 s; 100 of them exhaust memory, then exit 2 with "pencil: out of memory" and no FILE:LINE:COL
#declare L = array[100]
#for (I, 0, 99)
#declare L[I] = array[1e7];
#end
