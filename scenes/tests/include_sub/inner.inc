// helper for include_search_including_folder.pov
#debug "inner found\n"
