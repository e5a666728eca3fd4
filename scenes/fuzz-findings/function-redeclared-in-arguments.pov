// heap-use-after-free in ExpressionParser::callUserFunction: the argument list redeclares the function
#declare F = function(x) { x }
#declare Y = F(#declare F = 0; 1);
