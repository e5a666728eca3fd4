#macro Check(S)
  #if (S < 0)
  #error concat("bad size ", str(S, 0, 0))
  #end
#end
