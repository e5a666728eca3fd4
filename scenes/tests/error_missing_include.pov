// A missing include file lists the folders searched.
// args: -I include_lib
// expect error: error_missing_include.pov:6:10: no_such_file.inc
// expect stderr: include_lib
#version 3.7;
#include "no_such_file.inc"
