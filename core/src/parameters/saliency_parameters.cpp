#include "srs/parameters/saliency_parameters.hpp"

namespace srs {

void describe(SaliencyParameters& p, FieldVisitor& v) {
    v.field("working_width", p.workingWidth, 64, 4096, "saliency working width (sec 4.4)");
    v.field("working_height", p.workingHeight, 48, 4096, "saliency working height (sec 4.4)");
    v.field("pyramid_scales", p.pyramidScales, 4, 12, "Gaussian pyramid scales (eq 4.1)");
    v.field("centre_min", p.centreMin, 1, 10, "smallest centre scale c, from 1 (eq 4.2)");
    v.field("centre_max", p.centreMax, 1, 10, "largest centre scale c, from 1 (eq 4.2)");
    v.field("delta_min", p.deltaMin, 1, 10, "smallest surround offset s - c (eq 4.2)");
    v.field("delta_max", p.deltaMax, 1, 10, "largest surround offset s - c (eq 4.2)");
    v.field("map_scale", p.mapScale, 1, 12,
            "scale of the conspicuity maps and S_m (across-scale sum, Itti 1998)");
    v.field("colour_intensity_threshold", p.colourIntensityThreshold, 0.0, 1.0,
            "opponent colour only where intensity exceeds this fraction of its max (Itti 1998)");
    v.field("gabor_wavelength", p.gaborWavelength, 1.0, 100.0, "Gabor wavelength (pixels)");
    v.field("gabor_sigma", p.gaborSigma, 0.5, 50.0,
            "Gabor envelope sigma (pixels, isotropic: Greenspan 1994)");
    v.field("edge_canny_low", p.edgeCannyLow, 0.0, 1000.0, "long edges: Canny low threshold");
    v.field("edge_canny_high", p.edgeCannyHigh, 0.0, 1000.0, "long edges: Canny high threshold");
    v.field("long_edge_min_length", p.longEdgeMinLength, 1, 10000,
            "long edges: minimum pixels of one 8-connected edge (at working size)");
    v.field("skyline_enabled", p.skylineEnabled, "compute the skyline feature (sec 4.3)");
    v.field("skyline_dilation_radius", p.skylineDilationRadius, 0, 50,
            "skyline: dilation of the Canny edges before the sky search (pixels)");
    v.field("skyline_min_sky_height", p.skylineMinSkyHeight, 0.0, 0.5,
            "skyline: a column has sky when its sky is this fraction of the height");
    v.field("skyline_min_columns", p.skylineMinColumns, 0.0, 1.0,
            "skyline: fraction of columns that must have sky");
    v.field("skyline_min_brightness", p.skylineMinBrightness, -1.0, 1.0,
            "skyline: required sky-minus-ground mean intensity (intensity in [0,1])");
    v.field("skyline_min_blueness", p.skylineMinBlueness, -1.0, 1.0,
            "skyline: required sky-minus-ground mean blueness b/(r+g+b)");
    v.field("skyline_refine_radius", p.skylineRefineRadius, 0, 100,
            "skyline: per-column search radius for the luminosity/blueness step (pixels)");
    v.field("skyline_smoothing", p.skylineSmoothing, 1, 101,
            "skyline: running-median width over columns");
    v.field("skyline_thickness", p.skylineThickness, 1, 20, "skyline: line width in C_sky");
    v.field("n1_max", p.n1Max, 1e-6, 1e6, "M_g of N1 (eq 4.2)");
    v.field("n1_local_max_threshold", p.n1LocalMaxThreshold, 0.0, 1.0,
            "N1: local maxima below this fraction of M_g are ignored");
    v.field("n2_iterations", p.n2Iterations, 0, 100, "N2 iterations");
    v.field("n2_input_max", p.n2InputMax, 1e-6, 1e6, "N2 input range [0, max]");
    v.field("n2_excitation_sigma", p.n2ExcitationSigma, 1e-4, 1.0, "N2 excitation sigma / width");
    v.field("n2_inhibition_sigma", p.n2InhibitionSigma, 1e-4, 1.0, "N2 inhibition sigma / width");
    v.field("n2_excitation", p.n2Excitation, 0.0, 100.0, "N2 excitation strength c_ex");
    v.field("n2_inhibition", p.n2Inhibition, 0.0, 100.0, "N2 inhibition strength c_inh");
    v.field("n2_global_inhibition", p.n2GlobalInhibition, 0.0, 1.0,
            "N2 global inhibition, fraction of the maximum");
    v.field("entropy_bins", p.entropyBins, 2, 65536, "histogram bins of the entropy weight H");
    v.field("depth_weighting", p.depthWeighting, "S_dm = D̂_prox x S_m (eq 4.5)");
    v.field("roi_min", p.roiMin, 1, 1000, "N_roi_min (sec 4.5)");
    v.field("roi_max", p.roiMax, 1, 1000, "N_roi_max (sec 4.5)");
    v.field("t_edge_initial", p.tEdgeInitial, 0.0, 1.0,
            "initial t_edge: Canny high threshold as a fraction of the largest gradient of S_dm");
    v.field("t_edge_low_ratio", p.tEdgeLowRatio, 0.0, 1.0, "Canny low threshold / t_edge");
    v.field("roi_max_iterations", p.roiMaxIterations, 1, 1000, "t_edge adjustments at most");
    v.field("roi_disk_radius", p.roiDiskRadius, 0, 100, "dilation disk radius (pixels)");
    v.field("roi_cross_size", p.roiCrossSize, 0, 101, "dilation cross size (pixels)");
    v.field("roi_min_area", p.roiMinArea, 0.0, 1.0,
            "ROIs smaller than this fraction of the working area are not counted");
}

}  // namespace srs
