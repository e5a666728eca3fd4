// helper for include_chain.pov
#declare Level2 = 20;
#debug concat("@@level 2 sees ", str(Level1, 0, 0), "\n")
