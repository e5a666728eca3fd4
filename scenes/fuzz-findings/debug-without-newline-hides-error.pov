// exit 2 without a located message at the start of a line: #debug text without a newline is glued in front of "FILE:LINE:COL: error:"
#debug "progress: "
#error "y"
