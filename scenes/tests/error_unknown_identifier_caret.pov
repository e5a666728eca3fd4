// The error shows the source line and a caret under the offending token.
// expect error: error_unknown_identifier_caret.pov:6:10: undeclared identifier 'Colr'
// expect stderr:     box { 0, Colr }
// expect stderr:             ^
#version 3.7;
box { 0, Colr }
