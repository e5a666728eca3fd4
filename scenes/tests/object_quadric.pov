// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J } keeps its ten coefficients.
// expect: objects[0].type = "quadric"
// expect: objects[0].coefficients = [1, 2, 3, 4, 5, 6, 7, 8, 9, -10]
#version 3.7;
quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 }
