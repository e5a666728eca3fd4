// hang by the 10 s rule even in a release build: the 10-million-iteration loop limit is reached only after ~15 s with a three-statement body (~5 s for an empty one, >10 s under ASan)
#declare I = 0;
#while (I < 1e12)
#declare I = I + 1;
#declare A = sin(I) + cos(I);
#declare B = <I, A, 1>;
#end
