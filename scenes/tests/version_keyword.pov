// `version` follows #version; the JSON reports the final language version.
// expect debug-matches-povray
// expect: settings.version = 3.6
// expect: settings.version_set = true
#version 3.7;
#debug concat("@@", str(version, 0, 2), "\n")
#version 3.5;
#debug concat("@@", str(version, 0, 2), "\n")
#declare Saved = version;
#version 3.7;
#debug concat("@@", str(version, 0, 2), " ", str(Saved, 0, 2), "\n")
#version 3.6;
