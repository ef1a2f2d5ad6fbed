#pragma once
// Every tunable of the perception stage, with the defaults used in the paper's setup (D415 at
// ~0.6 m from the rod, 1280x720). Lengths in metres, angles in radians, image sizes in pixels;
// hues in OpenCV units (0-180, one unit = 2 degrees), saturation and value in 0-255.

namespace ropewrap::perception {

//! Gate applied before any hue statistic: grey, white or dark pixels have a meaningless hue.
struct ChromaGate {
  int min_saturation{60};
  int min_value{40};
};

struct RodEstimationConfig {
  // crop of the world-frame cloud (paper: between robot and camera, above the table)
  //! keep points at least this far in front (world x) of the marker
  double crop_front_of_marker_m{0.15};
  double crop_above_table_m{0.03};  //!< and this high above the tabletop (world z = 0)
  double crop_half_width_m{0.40};   //!< and within this |y| of the camera's y
  double voxel_m{0.004};            //!< voxel grid leaf
  double dbscan_eps_m{0.010};       //!< DBSCAN neighbourhood radius
  int dbscan_min_points{10};        //!< DBSCAN core-point threshold
  int min_cluster_points{300};      //!< smaller clusters are rope fragments or noise
  double bbox_pad_m{0.004};  //!< 3-D box padding (~3 sigma_z at 0.6 m: keeps the nearest points)
  ChromaGate gate{};
  //! closes the rod mask across the rope (a 25 x 5 px box: wider than the rope)
  int close_kernel_px{25};
  double min_radius_m{0.004};  //!< plausible rod radii
  double max_radius_m{0.10};
  double min_length_m{0.05};  //!< plausible rod lengths
  int icp_iterations{30};
  double icp_voxel_m{0.002};  //!< P' is thinned to this before ICP
  double icp_max_correspondence_m{0.02};
  int fit_max_points{6000};             //!< LM cylinder fit uses at most this many points of P'
  double fit_huber_m{0.0015};           //!< robust loss scale of the cylinder fit
  double length_trim_fraction{0.0003};  //!< rod ends from these quantiles of the axial extent
};

struct RopeEstimationConfig {
  ChromaGate gate{};
  double sigma_range{3.0};    //!< hue range = mu +- this many sigma (paper: 3)
  double min_sigma_hue{1.5};  //!< floor of the fitted sigma [hue units]: frames drift by ~2 units
  //! the range is widened by this on each side [hue units]: it is estimated on one frame and
  //! reused on every later one, and the hue drifts ~2 units per frame (2 x 2 between two); without
  //! it the wrap check lost a third of a red rope's pixels on a frame drifted the other way
  double frame_hue_drift{4.0};
  int min_rope_pixels{40};       //!< fewer rope pixels in Q' = "no rope on the rod"
  double min_hue_separation{8};  //!< rope and rod means closer than this [hue units] = same hue
  //! The hanging section's width is read in 60 rows from 10 px below the rod's lower outline,
  //! or from 10 px below this depth under it [m]: the end of a fixed section the robot holds
  //! there (the session sets it), which would merge with the active section in the image
  double width_below_held_section_m{0};
};

struct GraspSelectionConfig {
  int side_margin_px{120};  //!< sub-image: the rod box widened by this on each side
  int loose_hue_margin{6};  //!< M2 = hue range widened by this [hue units]
  ChromaGate loose_gate{30, 25};
  //! of M2's horizontal runs wider than this many rope diameters only the pixels within one
  //! diameter of M1 in the same row are kept (the table's beige beside an orange or red cord:
  //! a 60 px block carried the line off a paracord)
  double loose_max_width_diameters{3.0};
  int min_line_px{40};         //!< shorter skeleton lines are not rope sections
  int extrapolate_fit_px{60};  //!< a line ending before l_gp is extrapolated along its last part
  //! a line ending at least this far above the image's bottom edge ends where the rope does
  //! (the section is shorter than l_gp), not where the camera's view does
  int image_bottom_margin_px{10};
  //! a section whose end hangs in view less than this far past the grasp point is too short to
  //! take there: the spiral pulls the rope through the gripper by up to 30 mm, and in the variant
  //! sessions 7 of the 12 picks read up to 68 mm before such an end lost the rope in the spiral,
  //! none of the 4 read 93–110 mm before it (docs/design-notes.md)
  double min_tail_m{0.08};
  //! a line ending lower than this above the tabletop (world z = 0) ends where the rope reaches
  //! the table, which holds the rest of it, not at the rope's end
  double table_clearance_m{0.03};
  //! depth farther than this from the rope plane is ignored; a stiff cord's hanging section
  //! swings ~30-40 mm toward the camera after a wrap (15 mm placed the paracord's pick on the
  //! plane, 30 mm behind the cord)
  double depth_tolerance_m{0.06};
};

struct WrapQualityConfig {
  double below_rod_m{0.03};  //!< height region: the rod box extended this far below (paper: 30 px)
  double contact_runs{1.5};  //!< a first run longer than this many d = wraps in contact (paper;
                             //!< also one wider than a strand by d/2)
  //! rows this fraction of the rod's image height from its edges are skipped
  double edge_margin{0.15};
  //! the gap is the mean over the face's rows within this many d of the front meridian's row
  //! (the face's mean where none lies there); the area ratio q_a takes every row
  double gap_window_rope_diameters{2.0};
  //! strand slopes [px/px] differing by more = crossing candidates
  double crossing_min_slope_diff{0.25};
  //! a run of touching strands on the rod's face is counted as more than two only where one
  //! strand's run is at least this wide [px]: on thinner strands a pixel of slant or blending
  //! is a quarter strand (tight paracord turns, 3-4 px strands, had their sections hang 0.9-1 d
  //! left of the rightmost of three)
  double count_strands_min_px{6.0};
};

struct PerceptionConfig {
  RodEstimationConfig rod;
  RopeEstimationConfig rope;
  GraspSelectionConfig grasp;
  WrapQualityConfig wrap;
};

}  // namespace ropewrap::perception
