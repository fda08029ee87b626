#pragma once
// The published coefficient tables of NRLMSISE-00 (Picone, Hedin, Drob and Aikin 2002; the NRL
// distribution's BLOCK DATA GTD7BK), indexed from 0 as in the C release of the model: entry
// p[k] here is P(k+1) of the Fortran code. Data only; the model is in nrlmsise00.cpp.

namespace mast::msis {

/// Exospheric temperature expansion (PT).
extern const double kTemperature[150];
/// Expansions of the species at the lower boundary (PD): 0 He, 1 O, 2 N2, 3 the lower-boundary
/// temperature, 4 O2, 5 Ar, 6 H, 7 N, 8 anomalous O.
extern const double kDensity[9][150];
/// Temperature gradient at the lower boundary (PS).
extern const double kGradient[150];
/// Turbopause and chemistry corrections (PDL).
extern const double kTurbo[2][25];
/// Lower-boundary constants (PTM).
extern const double kLowerBoundary[10];
/// Per-species constants (PDM): 0 He, 1 O, 2 N2, 3 O2, 4 Ar, 5 H, 6 N, 7 anomalous O.
extern const double kSpecies[8][10];
/// Lower-thermosphere node temperatures TN1(2..5) (PTL).
extern const double kLowerThermo[4][100];
/// Mesosphere and stratosphere node temperatures and gradients (PMA).
extern const double kMiddleAtmo[10][100];
/// Middle-atmosphere averages (PAVGM).
extern const double kMiddleAverage[10];

}  // namespace mast::msis
