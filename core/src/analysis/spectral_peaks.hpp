#pragma once
// The dominant frequencies of a record, and whether two of them beat.
//
// The record (mean removed, Hann-windowed) is transformed by direct summation on a fine frequency
// grid rather than by an FFT: the grid can be much finer than 2 pi / duration (the peak's position
// to a small fraction of a bin without zero padding), and it only has to cover the band that holds
// the response. A peak is a local maximum of |X(omega)|, its frequency refined by a parabola
// through the grid points around it; the Hann window's side lobes lie 31 dB (a factor 0.028) below
// its main lobe, so peaks above `relative_threshold` of the largest are real components.
//
// Two components resolve when they are more than about two bins apart (Hann's main lobe is
// 4 pi / duration wide): two frequencies 1 rad/s apart need a record of about 13 s or more.
#include <vector>

namespace sloshwing::analysis {

struct SpectralPeak {
  double frequency = 0;  // [rad/time]
  double amplitude = 0;  // of the sinusoid that would give this peak
};

struct SpectrumOptions {
  double relative_threshold = 0.1;  // peaks below this fraction of the largest are dropped
  int points_per_bin = 8;           // grid points per 2 pi / duration
  double highest_frequency = 0;     // [rad/time]; 0: half the sampling rate
  int max_peaks = 6;
};

// t strictly increasing (uniform or nearly), y of the same length. Peaks largest first.
std::vector<SpectralPeak> dominant_frequencies(const std::vector<double>& t, const std::vector<double>& y,
                                               SpectrumOptions options = {});

// Two close components of similar size make the amplitude swing with the envelope period
// 2 pi / |omega_1 - omega_2|.
struct Beating {
  bool beating = false;
  double envelope_period = 0;  // [time]
  SpectralPeak first, second;  // the two components, larger first
};

struct BeatingOptions {
  // "Close": the envelope period is longer than two periods of the mean frequency, so the record
  // looks like one oscillation whose amplitude swings rather than like two tones.
  double max_relative_separation = 0.5;  // |w1 - w2| / mean(w1, w2)
  // "Similar size": the envelope swings between a1 + a2 and a1 - a2, by at least 1.5 : 1 at 0.2.
  double min_amplitude_ratio = 0.2;  // a2 / a1
};

// From the peaks of dominant_frequencies (largest first): the largest and the largest of the rest
// that is close to it.
Beating detect_beating(const std::vector<SpectralPeak>& peaks, BeatingOptions options = {});

}  // namespace sloshwing::analysis
