// helper for include_search_including_folder.pov
#include "inner.inc"
#debug "outer done\n"
