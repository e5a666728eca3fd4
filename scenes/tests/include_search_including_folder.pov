// An include file's own #include is looked up in that file's folder too
// (include_sub/outer.inc includes "inner.inc", which lives in include_sub/).
// expect debug: inner found
// expect debug: outer done
#version 3.7;
#include "include_sub/outer.inc"
