// POV-Ray's file access policy (Debian's povray.conf): a scene writes only in the working
// directory itself and below /tmp; nothing is created elsewhere.
// expect error: error_fileio_write_refused.pov:5:10: writing "fileio_data/out.txt" is not permitted
#version 3.7;
#fopen F "fileio_data/out.txt" write
