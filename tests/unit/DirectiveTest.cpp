#include "TestScene.h"

#include <catch2/catch.hpp>

using namespace pencil;
using namespace pencil::test;

TEST_CASE("#if / #elseif / #else pick one branch", "[directives]") {
    const char* scene = "#macro Pick(N) #if (N = 1) #debug \"one\\n\" #elseif (N = 2) #debug \"two\\n\" "
                        "#else #debug \"other\\n\" #end #end\nPick(1) Pick(2) Pick(7)\n";
    CHECK(debugOutput(scene) == "one\ntwo\nother\n");
}

TEST_CASE("#ifdef / #ifndef / #undef", "[directives]") {
    CHECK(debugOutput("#declare A = 1;\n#ifdef (A) #debug \"a\\n\" #end\n#undef A\n#ifndef (A) #debug \"gone\\n\" "
                      "#end\n") == "a\ngone\n");
    CHECK(debugOutput("#declare Arr = array[3];\n#declare Arr[1] = 5;\n#ifdef (Arr[1]) #debug \"set\\n\" #end\n"
                      "#ifndef (Arr[2]) #debug \"unset\\n\" #end\n") == "set\nunset\n");
}

TEST_CASE("#while re-evaluates its condition at #end", "[directives]") {
    CHECK(debugOutput("#declare I = 0;\n#while (I < 3) #debug str(I, 0, 0) #declare I = I + 1; #end\n#debug \"\\n\"\n") ==
          "012\n");
}

TEST_CASE("#for: inclusive end, steps, and the variable afterwards", "[directives]") {
    CHECK(debugOutput("#for (I, 1, 3) #debug str(I, 0, 0) #end #debug concat(\" \", str(I, 0, 0), \"\\n\")\n") ==
          "123 4\n");
    CHECK(debugOutput("#for (I, 3, 1, -1) #debug str(I, 0, 0) #end #debug \"\\n\"\n") == "321\n");
    // Eleven values from 0 to 1: the end is inclusive with a tolerance for float drift.
    CHECK(debugOutput("#declare N = 0; #for (I, 0, 1, 0.1) #declare N = N + 1; #end #debug str(N, 0, 0)\n") == "11\n");
    CHECK(debugOutput("#for (I, 3, 1) #debug \"never\" #end #debug str(I, 0, 0)\n") == "3\n");
}

TEST_CASE("#switch falls through until #break, #range is inclusive", "[directives]") {
    const char* body = "#switch (V) #case (1) #debug \"c1 \" #case (2) #debug \"c2 \" #break "
                       "#range (3, 4) #debug \"r34 \" #else #debug \"else \" #end #debug \"\\n\"\n";
    auto run = [&](const char* v) { return debugOutput(std::string("#declare V = ") + v + ";\n" + body); };
    CHECK(run("1") == "c1 c2 \n");
    CHECK(run("2") == "c2 \n");
    CHECK(run("3") == "r34 else \n");
    CHECK(run("4.5") == "else \n");
}

TEST_CASE("macros: parameters, locals, recursion, return values", "[directives][macros]") {
    CHECK(debugOutput("#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end\n"
                      "#declare F = Fact(5);\n#debug str(F, 0, 0)\n") == "120\n");
    CHECK(debugOutput("#macro Twice(A) A * 2 #end\n#declare R = Twice(4) + 1;\n#debug str(R, 0, 0)\n") == "9\n");
    CHECK(debugOutput("#declare L = 1;\n#macro M() #local L = 5; #debug str(L, 0, 0) #end\nM()\n#debug str(L, 0, 0)\n") ==
          "51\n");
}

TEST_CASE("a bare identifier argument is passed by reference", "[directives][macros]") {
    CHECK(debugOutput("#macro Inc(P) #declare P = P + 1; #end\n#declare X = 1;\nInc(X)\nInc(X)\n#debug str(X, 0, 0)\n") ==
          "3\n");
    CHECK(debugOutput("#macro Inc(P) #declare P = P + 1; #end\n#declare X = 1;\nInc((X))\n#debug str(X, 0, 0)\n") ==
          "1\n");
}

TEST_CASE("#declare writes an existing local; #local shadows", "[directives][scopes]") {
    CHECK(debugOutput("#macro M() #local L = 10; #declare L = 20; #debug str(L, 0, 0) #end\nM()\n"
                      "#ifndef (L) #debug \" no global\" #end\n") == "20 no global\n");
}

TEST_CASE("arrays: initialisers, multi-dimensional, dimension_size, copies", "[directives][arrays]") {
    CHECK(debugOutput("#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} };\n"
                      "#debug concat(str(A[1][2], 0, 0), str(dimension_size(A, 1), 0, 0), "
                      "str(dimension_size(A, 2), 0, 0), str(dimensions(A), 0, 0))\n") == "6232\n");
    CHECK(debugOutput("#declare A = array[2];\n#declare A[0] = 1;\n#declare B = A;\n#declare B[1] = 7;\n"
                      "#ifndef (A[1]) #debug \"deep copy\" #end\n") == "deep copy\n");
}

TEST_CASE("user functions capture floats when declared", "[directives][functions]") {
    CHECK(debugOutput("#declare K = 1;\n#declare F = function { K + x }\n#declare K = 2;\n#debug str(F(0, 0, 0), 0, 0)\n") ==
          "1\n");
    CHECK(debugOutput("#declare G = function(a, b) { a * b + 1 }\n#debug str(G(3, 4), 0, 0)\n") == "13\n");
}

TEST_CASE("#version sets the version identifier", "[directives]") {
    CHECK(debugOutput("#version 3.5;\n#debug concat(str(version, 0, 2), \"\\n\")\n#version 3.7;\n#debug str(version, 0, 2)\n") ==
          "3.50\n3.70\n");
}

TEST_CASE("command-line declarations (-D NAME=VALUE) are visible to the scene", "[directives]") {
    ParseOptions o;
    o.declares = {{"Size", "2.5"}, {"Name", "\"hi\""}};
    CHECK(debugOutput("#debug concat(str(Size, 0, 1), Name)\n", o) == "2.5hi\n");
}
