// POV-Ray's file access policy (Debian's povray.conf): a scene writes only in the working
// directory itself and below /tmp; nothing is created elsewhere. (An absolute path outside
// both, so that the test means the same wherever the checkout lies.)
// expect error: error_fileio_write_refused.pov:6:10: writing "/usr/lib/pencil-fileio-test.txt" is not permitted
#version 3.7;
#fopen F "/usr/lib/pencil-fileio-test.txt" write
