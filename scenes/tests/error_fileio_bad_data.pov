// A word in a data file: the error points into the data file.
// expect error: fileio_data/bad.txt:1:7: expected a float, vector or string literal in the data of #read
#version 3.7;
#fopen F "fileio_data/bad.txt" read
#read (F, A, B, C)
