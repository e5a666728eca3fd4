// ASan stack overflow before the 1000-deep function-call limit (evaluateFunction -> parseNumeric -> ... -> callUserFunction); release stops with a 1000-line call chain
#declare F = function(x) { F(x) }
#declare G = F(1);
