#pragma once
// Pinhole camera model of a registered RGB-D camera (colour and depth share these intrinsics,
// as a RealSense "aligned depth to colour" stream does).
//
// Pixel (u, v) has its origin at the top-left pixel's centre; u grows right, v down. Points are
// in the camera's optical frame [m] (pose.hpp). `d415(width, height)` gives Intel RealSense
// D415 colour-stream defaults at 1280x720 or 640x480 (notes/perception-findings.md §6).

#include <Eigen/Core>
#include <string>

#include "core/result.hpp"

namespace ropewrap {

struct CameraIntrinsics {
  int width{1280};   //!< image width [px]
  int height{720};   //!< image height [px]
  double fx{920.0};  //!< focal length along u [px]
  double fy{920.0};  //!< focal length along v [px]
  double cx{639.5};  //!< principal point u [px]
  double cy{359.5};  //!< principal point v [px]

  //! D415 colour intrinsics: fx = fy = 920 px at 720 rows (613.3 at 480 rows: the focal length
  //! scales with the height), principal point at the image centre.
  static CameraIntrinsics d415(int width, int height);

  //! Vertical field of view [rad] = 2 atan(height / (2 fy)).
  double fovy_rad() const;

  //! Pixel of a camera-frame point; precondition p.z() > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const;

  //! Camera-frame point at pixel (u, v) and optical depth z [m].
  Eigen::Vector3d unproject(double u, double v, double z) const;

  //! Checks sizes > 0, finite focal lengths > 0 and a principal point inside the image;
  //! kInvalidArgument naming the bad field otherwise.
  Status validate() const;
};

//! RealSense D415 stereo depth constants used by the synthetic camera and by tests.
struct D415Depth {
  double baseline_m{0.055};       //!< stereo baseline [m]
  double subpixel{0.08};          //!< disparity RMS [px]; sigma_z = z² subpixel / (fx B)
  double depth_unit_m{0.001};     //!< quantisation step of the z16 stream [m]
  double min_z_m_at_1280{0.44};   //!< Min-Z at 1280 px width [m]; scales with width
  double max_z_m{3.0};            //!< beyond this depth is reported invalid [m]
  double dropout_fraction{0.01};  //!< random invalid pixels
  double grazing_cos{0.2};        //!< surfaces seen at |cos(incidence)| below this drop out

  //! Depth RMS [m] at optical depth z for focal length fx [px].
  double sigma_z(double z_m, double fx_px) const {
    return z_m * z_m * subpixel / (fx_px * baseline_m);
  }
};

}  // namespace ropewrap
