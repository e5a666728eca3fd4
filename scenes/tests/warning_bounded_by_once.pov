// bounded_by on an object cheap to intersect: POV-Ray drops the bounding object and keeps only
// its box; pencil does the same and says so once per scene however often it appears.
// expect warning: warning_bounded_by_once.pov:6:15: warning: bounded_by: only its bounding box is used
// expect: len(objects) = 2
#version 3.7;
sphere { 0, 1 bounded_by { box { -1, 1 } } }
sphere { x, 1 bounded_by { box { 0, 2 } } }
