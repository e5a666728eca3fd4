// helper for include_search_path.pov (found through -I include_lib)
#declare LibValue = 2.5;
#debug "@@from library\n"
