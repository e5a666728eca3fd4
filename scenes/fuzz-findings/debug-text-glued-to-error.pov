// exit 2 where the error does not start a line: #debug text without a newline is glued to the front of "FILE:LINE:COL: error:"
#debug "x"
#error "y"
