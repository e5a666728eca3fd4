// background and global_settings.
// expect: settings.background = [0.1, 0.2, 0.3, 0, 0]
// expect: settings.assumed_gamma = 1
// expect: settings.max_trace_level = 12
// expect: settings.adc_bailout = 0.01
// expect: settings.ambient_light = [0.5, 0.5, 0.5]
#version 3.7;
background { color rgb <0.1, 0.2, 0.3> }
global_settings { assumed_gamma 1.0 max_trace_level 12 adc_bailout 0.01 ambient_light rgb 0.5 }
