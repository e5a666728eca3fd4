// Defaults of global settings when none are given.
// expect: settings.background = [0, 0, 0, 0, 0]
// expect: settings.assumed_gamma = null
// expect: settings.max_trace_level = 5
// expect: settings.adc_bailout = 0.0039215686274509803
// expect: settings.ambient_light = [1, 1, 1]
// expect: settings.version = 3.7
// expect: settings.version_set = true
#version 3.7;
sphere { 0, 1 }
