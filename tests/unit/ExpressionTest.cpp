#include "TestScene.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pencil;
using namespace pencil::test;

TEST_CASE("arithmetic precedence and associativity", "[expressions]") {
    CHECK(evalFloat("1 + 2 * 3") == 7);
    CHECK(evalFloat("(1 + 2) * 3") == 9);
    CHECK(evalFloat("8 / 2 / 2") == 2);
    CHECK(evalFloat("8 - 2 - 2") == 4);
    CHECK(evalFloat("2 * -3") == -6);
    CHECK(evalFloat("- -2") == 2);
    CHECK(evalFloat("!2 + 1") == 1);
}

TEST_CASE("logic and comparisons: & and | share a level, = has a tolerance", "[expressions]") {
    CHECK(evalFloat("(1 | 0 & 0)") == 0);
    CHECK(evalFloat("(0 & 0 | 1)") == 1);
    CHECK(evalFloat("(1 < 2 < 3)") == 1);
    CHECK(evalFloat("(3 > 2 > 1)") == 0);
    CHECK(evalFloat("(1 = 1 + 1e-11)") == 1);
    CHECK(evalFloat("(1 != 1 + 1e-9)") == 1);
    CHECK(evalFloat("(2 <= 2)") == 1);
    CHECK(evalFloat("(2 >= 3)") == 0);
}

TEST_CASE("the ternary operator is right-associative", "[expressions]") {
    CHECK(evalFloat("(1 ? 2 : 0 ? 3 : 4)") == 2);
    CHECK(evalFloat("(0 ? 2 : 0 ? 3 : 4)") == 4);
}

TEST_CASE("declarations take the additive level only, as POV-Ray", "[expressions]") {
    CHECK(errorOf("#version 3.7;\n#declare A = 1 < 2;\n").find("test.pov:2:16:") == 0);
    CHECK(debugOutput("#declare A = (1 < 2);\n#debug str(A, 0, 0)\n") == "1\n");
}

TEST_CASE("floats promote to vectors; shorter vectors pad with zeros", "[expressions]") {
    CHECK(debugOutput("#debug vstr(3, 1 + <1,2,3>, \",\", 0, 0)\n") == "2,3,4\n");
    CHECK(debugOutput("#debug str((<1,2> + <1,2,3>).z, 0, 0)\n") == "3\n");
    CHECK(debugOutput("#declare V = <1,2,3> * 2; #debug vstr(3, V, \" \", 0, 1)\n") == "2.0 4.0 6.0\n");
}

TEST_CASE("member access on vectors and colours", "[expressions]") {
    CHECK(evalFloat("<1,2,3>.z") == 3);
    CHECK(evalFloat("-<1,2,3>.y") == -2);
    CHECK(evalFloat("(rgb <0.5, 0.25, 0.1>).gray") == Approx(0.30715));
    CHECK(evalFloat("(rgbft <1,2,3,4,5>).transmit") == 5);
    CHECK(evalFloat("(<1,2,3,4>).t") == 4);
}

TEST_CASE("colour keywords", "[expressions][colour]") {
    CHECK(debugOutput("#declare C = rgbf 0.3; #debug vstr(5, C, \",\", 0, 1)\n") == "0.3,0.3,0.3,0.3,0.0\n");
    CHECK(debugOutput("#declare C = rgbt <1,0,0,0.5>; #debug vstr(5, C, \",\", 0, 1)\n") == "1.0,0.0,0.0,0.0,0.5\n");
    CHECK(debugOutput("#declare C = color red .2+.3 green 1; #debug vstr(5, C, \",\", 0, 1)\n") ==
          "0.5,1.0,0.0,0.0,0.0\n");
    CHECK(debugOutput("#declare C = color rgb <1,0,0> green 1 filter .5; #debug vstr(5, C, \",\", 0, 1)\n") ==
          "1.0,1.0,0.0,0.5,0.0\n");
    // A bare float used as a colour sets all five components.
    CHECK(debugOutput("#declare C = color 0.5; #debug vstr(5, C, \",\", 0, 1)\n") == "0.5,0.5,0.5,0.5,0.5\n");
    CHECK(debugOutput("#declare C = rgb 1+1*2; #debug vstr(3, C, \",\", 0, 0)\n") == "3,3,3\n");
}

TEST_CASE("math functions", "[expressions][functions]") {
    CHECK(evalFloat("sin(pi/2)") == Approx(1));
    CHECK(evalFloat("cos(0)") == 1);
    CHECK(evalFloat("atan2(1, 1)") == Approx(M_PI / 4));
    CHECK(evalFloat("sqrt(16)") == 4);
    CHECK(evalFloat("pow(2, 10)") == 1024);
    CHECK(evalFloat("log(1000)") == Approx(3));
    CHECK(evalFloat("ln(exp(2))") == Approx(2));
    CHECK(evalFloat("int(-2.5)") == -2);
    CHECK(evalFloat("floor(-2.5)") == -3);
    CHECK(evalFloat("ceil(2.1)") == 3);
    CHECK(evalFloat("mod(-7, 3)") == -1);
    CHECK(evalFloat("div(-7, 2)") == -3);
    CHECK(evalFloat("min(3, 1, 2)") == 1);
    CHECK(evalFloat("max(3, 1, 5)") == 5);
    CHECK(evalFloat("abs(-4)") == 4);
    CHECK(evalFloat("degrees(pi)") == Approx(180));
    CHECK(evalFloat("radians(90)") == Approx(M_PI / 2));
    CHECK(evalFloat("select(-1, 10, 20)") == 10);
    CHECK(evalFloat("select(0, 10, 20, 30)") == 20);
    CHECK(evalFloat("select(1, 10, 20, 30)") == 30);
    CHECK(evalFloat("vlength(<3, 4, 0>)") == 5);
    CHECK(evalFloat("vdot(<1,2,3>, <4,5,6>)") == 32);
    CHECK(evalFloat("vcross(x, y).z") == 1);
    CHECK(evalFloat("vnormalize(<0, 3, 4>).z") == Approx(0.8));
    CHECK(evalFloat("bitwise_and(12, 10)") == 8);
    CHECK(evalFloat("sqr(3)") == 9);
}

TEST_CASE("vrotate and vaxis_rotate turn the way POV-Ray's rotate does", "[expressions][transforms]") {
    CHECK(debugOutput("#debug vstr(3, vrotate(<1,0,0>, <0,0,90>), \",\", 0, 6)\n") == "0.000000,1.000000,0.000000\n");
    CHECK(debugOutput("#debug vstr(3, vrotate(x, <0,90,0>), \",\", 0, 6)\n") == "0.000000,0.000000,-1.000000\n");
    CHECK(debugOutput("#debug vstr(3, vaxis_rotate(x, z, 90), \",\", 0, 6)\n") == "0.000000,1.000000,0.000000\n");
    // vrotate applies x, then y, then z.
    CHECK(debugOutput("#debug vstr(3, vrotate(<1,2,3>, <30,45,60>), \",\", 0, 6)\n") ==
          "1.424704,2.931761,1.837117\n");
}

TEST_CASE("seed and rand follow POV-Ray's generator", "[expressions][random]") {
    // The generator is state' = state * 1812433253 + 12345 (mod 2^32), output state' / (2^32 - 1).
    std::uint32_t state = 42;
    std::string want;
    for (int i = 0; i < 3; ++i) {
        state = state * 1812433253u + 12345u;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.12f\n", state / 4294967295.0);
        want += buf;
    }
    CHECK(debugOutput("#declare S = seed(42);\n#for (I, 1, 3) #debug concat(str(rand(S), 0, 12), \"\\n\") #end\n") == want);
    CHECK(evalFloat("seed(5) + seed(6)") == 1); // seed returns the stream's index: 0 and 1
}

TEST_CASE("strings", "[expressions][strings]") {
    CHECK(debugOutput("#debug concat(\"a\", \"b\", \"c\")\n") == "abc\n");
    CHECK(debugOutput("#debug str(3.14159, 0, 2)\n") == "3.14\n");
    CHECK(debugOutput("#debug str(3.14159, 8, 2)\n") == "    3.14\n");
    CHECK(debugOutput("#debug str(-3.14159, -8, 2)\n") == "-0003.14\n");
    CHECK(debugOutput("#debug str(3.14159, 0, -1)\n") == "3.141590\n");
    CHECK(debugOutput("#debug substr(\"Hello\", 2, 3)\n") == "ell\n");
    CHECK(debugOutput("#debug strupr(\"abc\")\n") == "ABC\n");
    CHECK(debugOutput("#debug strlwr(\"ABC\")\n") == "abc\n");
    CHECK(debugOutput("#debug chr(65)\n") == "A\n");
    CHECK(debugOutput("#debug vstr(3, 5, \",\", 0, 1)\n") == "5.0,0.0,0.0\n");
    CHECK(evalFloat("strlen(\"hello\")") == 5);
    CHECK(evalFloat("strcmp(\"a\", \"c\")") == -2);
    CHECK(evalFloat("strcmp(\"abc\", \"ab\")") == 99);
    CHECK(evalFloat("val(\"3.5abc\")") == 3.5);
    CHECK(evalFloat("asc(\"A\")") == 65);
}

TEST_CASE("constants", "[expressions]") {
    CHECK(evalFloat("pi") == Approx(M_PI));
    CHECK(evalFloat("true + yes + on") == 3);
    CHECK(evalFloat("false + no + off") == 0);
    CHECK(evalFloat("clock") == 0);
    CHECK(evalFloat("version") == Approx(3.7));
    CHECK(evalFloat("image_width") == 320);
    CHECK(evalFloat("t.t + u.u + v.v") == 3);
}
