// #fopen of a file to read that is nowhere: the message lists the folders searched.
// expect error: error_fileio_missing.pov:4:10: cannot find the file "no_such_data.txt" to read
#version 3.7;
#fopen F "no_such_data.txt" read
