// Integer hash and float function shared by the parity kernel (its C++ twin is in gl_parity_test.cpp).
#pragma once

uint brume_hash(uint x) {
  // PCG-style integer mix: exact on every backend, so parity must be bit-exact.
  x = x * 747796405u + 2891336453u;
  uint w = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
  return (w >> 22u) ^ w;
}

float brume_rational(float x) {
  // A mul, an add, a division and a sqrt: each has a GLSL precision bound (see the test).
  return (x * x + 1.0) / (x + 2.0) + sqrt(x);
}
