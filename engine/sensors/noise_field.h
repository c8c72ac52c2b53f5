#pragma once
// A frame's worth of standard normal draws, seeded by one draw of the sensor stream, so a
// frame costs one step of the stream whatever its size.
#include <random>

#include "engine/image/image.h"

namespace avt {

// Fills every value of `field` (already sized) with N(0, 1) draws: the inverse normal CDF
// at 65536 equally likely quantiles (tails to 4.3 sigma, rescaled to unit variance), indexed
// by a splitmix64 sequence that one draw of `rng` seeds. Six times faster than cv::RNG's
// normal fill on these machines, and exactly normal up to the quantisation of the quantiles.
template <int Channels>
void fill_standard_normal(std::mt19937_64& rng, Image<float, Channels>& field);

}  // namespace avt
