// unbounded string growth: runs until allocation fails, then exit 2 with "pencil: out of memory" (no FILE:LINE:COL); without a memory limit it takes all RAM
#declare S = "ab";
#while (1)
#declare S = concat(S, S);
#end
