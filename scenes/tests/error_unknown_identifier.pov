// An undeclared identifier is reported at the identifier, with a suggestion.
// expect error: error_unknown_identifier.pov:6:15: undeclared identifier 'Radus'
// expect stderr: did you mean 'Radius'?
#version 3.7;
#declare Radius = 2;
sphere { 0, 2*Radus }
