// --no-warnings (-w) silences warnings; errors and #debug output are still shown.
// args: --no-warnings
// expect no-warning
// expect debug: still printed
sphere { 0, 1 bounded_by { box { -1, 1 } } }
#debug "still printed\n"
