// Without a #version directive POV-Ray 3.7's `version` is 3.7 while the
// scene parses (the 3.62 legacy mode only applies to the finished scene).
// expect debug-matches-povray
// The JSON reports the value `version` has (3.7) and that no #version was set; the tracer
// applies the legacy rules from version_set.
// expect: settings.version_set = false
// expect: settings.version = 3.7
#debug concat("@@", str(version, 0, 3), "\n")
sphere { 0, 1 }
