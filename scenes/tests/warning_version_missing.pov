// A scene without #version gets one warning naming the legacy mode POV-Ray 3.7 applies.
// The exact text is in warning_version_missing.stderr.
// expect warning: warning_version_missing.pov:1:1: warning: no #version directive
sphere { 0, 1 }
