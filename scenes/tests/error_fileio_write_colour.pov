// #write takes strings and float or vector expressions; a colour keyword is an error, as in POV-Ray.
// expect error: error_fileio_write_colour.pov:5:12: expected a string or a float or vector expression in #write
#version 3.7;
#fopen F "fileio_write_roundtrip.txt" append
#write (F, rgb <1, 0, 0>)
