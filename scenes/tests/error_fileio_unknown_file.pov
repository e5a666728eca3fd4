// #read from an identifier that is not an open file.
// expect error: error_fileio_unknown_file.pov:5:8: 'Data' is not an open file (it is a float)
#version 3.7;
#declare Data = 1;
#read (Data, X)
