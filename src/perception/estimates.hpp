#pragma once
// What perception hands on: the estimates of the paper's §III and §IV-A/§IV-D, in the world
// frame and SI units, each with the image evidence it came from. `to_json` writes one as a JSON
// object's text with the DESIGN §3.3 keys (radius_mm, diameter_px, ...) plus diagnostics.

#include <array>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace ropewrap::perception {

//! Camera extrinsics from the fiducial marker (or taken from camera.yaml).
struct CameraLocalisation {
  Pose T_world_camera{Pose::Identity()};
  std::string source;               //!< "marker" or "camera.yaml"
  double reprojection_error_px{0};  //!< RMS over the four corners (0 for camera.yaml)
  std::array<cv::Point2f, 4> marker_corners_px{};  //!< as detected (marker only)
};

struct RodEstimate {
  Eigen::Vector3d center_world{0, 0, 0};  //!< midpoint of the axis segment [m]
  Eigen::Vector3d axis_world{0, 1, 0};    //!< unit axis, pointing to world +y (or +x)
  double radius_m{0};
  double length_m{0};
  double fit_rms_m{0};                  //!< RMS radial residual of the cylinder fit
  int fit_points{0};                    //!< points of P' in the fit
  double icp_rms_m{0};                  //!< template ICP residual
  std::array<cv::Point2f, 4> box_px{};  //!< maximum inscribed rectangle Q' (paper's red box)
  //! Projected silhouette of the fitted cylinder: top-left, top-right, bottom-right,
  //! bottom-left (left/right in the image; top/bottom by image rows).
  std::array<cv::Point2f, 4> outline_px{};
  Pose T_world_camera{Pose::Identity()};  //!< extrinsics the estimate is expressed with
  int cluster_points{0};                  //!< voxels in the chosen DBSCAN cluster
  double hue{0};                          //!< k-means centre of the rod class [hue units]

  //! Image scale at the rod's front surface [m per px] (depth of the front / fx).
  double front_scale_m_per_px(double fx) const;
};

//! Hue interval in OpenCV units [0, 180); lo > hi means it wraps through 0 (red).
struct HueRange {
  double lo{0};
  double hi{0};
  bool contains(double hue) const;
  double width() const;
};

struct RopeEstimate {
  double diameter_m{0};
  double diameter_px{0};
  //! the paper's: short side of the largest piece's min-area rectangle
  double diameter_px_on_rod{0};
  std::string diameter_source;  //!< "hanging section" or "rod rectangle"
  HueRange hue;
  double hue_mean{0};             //!< fitted Gaussian mean [hue units]
  double hue_sigma{0};            //!< fitted Gaussian sigma [hue units]
  double rod_hue_mean{0};         //!< mean hue of the rod side of the Otsu split
  double otsu_threshold{0};       //!< [hue units, unrotated]
  int rope_pixels{0};             //!< rope pixels in Q'
  cv::RotatedRect min_area_rect;  //!< of the rope's largest piece on the rod
};

//! One rope section found below the rod and the chosen point on it.
struct SectionPoint {
  std::vector<cv::Point> line_px;  //!< skeleton line, from the rod's lower edge downward
  cv::Point2f point_px{0, 0};      //!< the point at l_gp
  Eigen::Vector3d point_world{0, 0, 0};
  bool from_depth{false};    //!< true: depth; false: rod-tangent plane
  bool extrapolated{false};  //!< the line ended before l_gp and was extended
  double line_length_m{0};
  Eigen::Vector3d end_world{0, 0, 0};  //!< the line's last pixel, placed as its other points
};

//! The hanging sections' skeleton lines in a frame, each from the rod's lower edge downward.
struct RopeSections {
  std::vector<cv::Point> active_px;                //!< the section the left gripper picks
  std::optional<std::vector<cv::Point>> fixed_px;  //!< the held section, when it is visible
  std::string fixed_note;                          //!< why `fixed_px` is empty
};

struct GraspSelection {
  SectionPoint active;                //!< the section the left gripper picks
  std::optional<SectionPoint> fixed;  //!< the held section, when it is visible
  std::string fixed_note;             //!< why `fixed` is empty
  double l_gp_m{0};
};

//! The fixed section where the robot holds it (the right gripper's grasp of
//! planning/fixed_section_hold.hpp): from where the first frame puts its top, behind the rod
//! level with its axis, to the finger tips (straight below it, or along the rod, which pulls the
//! top toward the grasp: check_wrap), world frame [m].
struct HeldSection {
  Eigen::Vector3d top_world{0, 0, 0};
  Eigen::Vector3d grasp_world{0, 0, 0};
};

struct WrapQuality {
  double height_px{0};  //!< h: valley of the last wrap below the rod's lower edge, >= d/2
  double height_m{0};
  cv::Point2f valley_px{0, 0};
  bool last_wrap_found{false};  //!< false: nothing of the last wrap below the rod (h = d/2)
  double rope_area_px{0};       //!< S_r
  double gap_area_px{0};        //!< S_g
  double q_a{0};                //!< S_g / (S_g + S_r); 0 when both are 0
  //! the gap between the last two wraps on the rod's front: their mean over the face's rows
  //! within `gap_window_rope_diameters` d of the row where the front meridian (level with the
  //! axis, facing the camera) lies, where the truth measures it; when the last wrap went back, the
  //! hanging section's signed distance from the rightmost earlier turn minus d (< 0, as the
  //! truth's front gap: a turn laid exactly over the previous one reads −d)
  double gap_m{0};
  int gap_rows{0};      //!< rows that measured a gap (or contact)
  bool crossed{false};  //!< two wraps cross each other on the rod's front
  //! crossed because the last wrap went back: rope on the face beyond the hanging section that
  //! continues it, i.e. the last turn lies on the fixed section's side of earlier ones
  bool went_back{false};
  std::string crossing_note;  //!< the evidence when `crossed`
};

// Each estimate as the text of one JSON object, lengths in mm, pixels in px (`ropewrap perceive`
// writes them as they come).
std::string to_json(const CameraLocalisation& c);
std::string to_json(const RodEstimate& r);
std::string to_json(const RopeEstimate& r);
std::string to_json(const GraspSelection& g);
std::string to_json(const WrapQuality& w);

}  // namespace ropewrap::perception
