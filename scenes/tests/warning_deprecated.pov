// An identifier declared deprecated warns where it is used: at every use, or with `once`
// at the first only. The exact text is in warning_deprecated.stderr.
// expect warning: warning_deprecated.pov:8:13: warning: 'Old_Radius' is deprecated: use New_Radius
#version 3.7;
#declare deprecated once "use New_Radius" Old_Radius = 1;
#declare deprecated Old_Size = 2;
#declare New_Radius = 1;
sphere { 0, Old_Radius }
sphere { x, Old_Radius }
sphere { y, Old_Size }
sphere { z, Old_Size }
