// #read from a file opened for writing (append, so that the file is left as it is).
// expect error: error_fileio_read_write_file.pov:5:8: cannot read from "fileio_write_roundtrip.txt": it is open for writing only
#version 3.7;
#fopen F "fileio_write_roundtrip.txt" append
#read (F, X)
