#pragma once
// POV-Ray 3.7's solid noise (texture.cpp: Noise, DNoise, Turbulence, DTurbulence, cycloidal,
// Triangle_Wave), re-derived from its definition so that patterns agree with POV-Ray's to
// rounding: the same lattice hash, the same table of random values, the same order of sums.
#include "pencil/parser/Scene.h"

#include <cstddef>

namespace pencil::patterns {

// Scalar noise in [0, 1] at p for noise_generator 1 (original), 2 (range-corrected) or 3
// (Perlin's gradient noise).
double noise(const Vec3& p, int generator);
// Vector-valued noise (the same for every generator, as in POV-Ray).
Vec3 dnoise(const Vec3& p);
// Fractal sums over octaves (lambda scales the point, omega the amplitude, per octave).
double turbulence(const Vec3& p, const Turbulence& turb, int generator);
Vec3 dturbulence(const Vec3& p, const Turbulence& turb);
// sin(2 pi v) as POV-Ray computes it (through the fraction of v), and its triangle wave.
double cycloidal(double v);
double triangleWave(double v);
// The lattice hash of three integers (their low 12 bits), as POV-Ray's Hash3d.
int hash3d(int a, int b, int c);
// POV-Ray's table of 32768 uniform random numbers in [0, 1) for patterns (crackle's cell
// points): the first outputs of a default-seeded mt19937, each divided by 2^32.
double patternRandom(std::size_t index);

} // namespace pencil::patterns
