// Unsupported objects are errors that name the feature.
// expect error: error_unsupported_torus.pov:4:1: torus
#version 3.7;
torus { 1, 0.25 }
