#pragma once
// Parameters of the modified Itti saliency model and the salient ROIs (thesis chapter 4).
// Scales are counted from 1 as in the thesis: P_1 is the 512x384 composite feature (eq 4.1).
#include "srs/parameters/field_visitor.hpp"

namespace srs {

struct SaliencyParameters {
    int workingWidth = 512;  ///< sec 4.4
    int workingHeight = 384;
    int pyramidScales = 8;  ///< eq 4.1: P_1 ... P_8
    int centreMin = 2;      ///< c ∈ {2,3,4} (eq 4.2)
    int centreMax = 4;
    int deltaMin = 3;  ///< s = c + δ, δ ∈ {3,4}
    int deltaMax = 4;
    int mapScale = 4;  ///< scale of the conspicuity maps and S_m (Itti's across-scale sum)
    // opponent colour (Itti 1998): chromaticity only where intensity > this fraction of its max
    double colourIntensityThreshold = 0.1;
    // orientation: even Gabor bank at 0/45/90/135° on the intensity, isotropic envelope
    double gaborWavelength = 6.0;
    double gaborSigma = 2.0;
    // long edges (sec 4.2): Canny on intensity (8-bit thresholds), connected edges ≥ length
    double edgeCannyLow = 40.0;
    double edgeCannyHigh = 120.0;
    int longEdgeMinLength = 40;  ///< edge pixels of one 8-connected edge, at the working size
    // skyline (sec 4.3)
    bool skylineEnabled = true;
    int skylineDilationRadius = 2;       ///< closes gaps between ground edges (pixels)
    double skylineMinSkyHeight = 0.04;   ///< a column has sky if it is this fraction of H tall
    double skylineMinColumns = 0.15;     ///< fraction of columns that must have sky
    double skylineMinBrightness = 0.02;  ///< sky mean intensity - ground mean intensity, ≥
    double skylineMinBlueness = 0.0;     ///< sky mean blueness - ground mean blueness, ≥
    int skylineRefineRadius = 6;         ///< per-column search around the texture boundary
    int skylineSmoothing = 9;            ///< running-median width over columns (odd)
    int skylineThickness = 3;            ///< pixels of the skyline in the C_sky map
    // N1 (eq 4.2) and N2 (Itti & Koch 2001, SPEC §2.4)
    double n1Max = 1.0;                ///< M_g
    double n1LocalMaxThreshold = 0.1;  ///< local maxima below this fraction of M_g are ignored
    int n2Iterations = 3;
    double n2InputMax = 10.0;
    double n2ExcitationSigma = 0.02;  ///< fraction of the map width
    double n2InhibitionSigma = 0.25;
    double n2Excitation = 0.5;  ///< c_ex
    double n2Inhibition = 1.5;  ///< c_inh
    double n2GlobalInhibition = 0.02;
    int entropyBins = 256;  ///< histogram bins of H (eq 4.4) over [0, M_g]
    // depth weighting (eq 4.5)
    bool depthWeighting = true;
    // ROIs (sec 4.5)
    int roiMin = 2;              ///< N_roi_min
    int roiMax = 8;              ///< N_roi_max
    double tEdgeInitial = 0.4;   ///< Canny high threshold / max gradient of S_dm (MATLAB-like)
    double tEdgeLowRatio = 0.4;  ///< Canny low threshold = ratio x t_edge (MATLAB's 0.4)
    int roiMaxIterations = 12;
    int roiDiskRadius = 16;
    int roiCrossSize = 5;
    double roiMinArea = 0.002;  ///< ROIs smaller than this fraction of the frame are dropped
};

void describe(SaliencyParameters& p, FieldVisitor& v);

}  // namespace srs
