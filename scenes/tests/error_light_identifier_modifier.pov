// After a light_source identifier POV-Ray takes only transforms and a colour
// ("No matching } in 'light_source'"); light_source { Lamp translate x color rgb 0.5 } is taken.
// expect error: error_light_identifier_modifier.pov:7:21: expected a transform, a colour or '}' after a light_source identifier, found 'fade_distance'
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Lamp = light_source { <2, 4, -3> color rgb 1 }
light_source { Lamp fade_distance 2 }
sphere { 0, 1 }
