# Paper scenario Rod1 x Rope1 (Ma & Xiao, Table III). Rod1: r = 21 mm, 120 mm long, blue,
# cantilevered from a post at its right (-y) end.
# Rope1: light chunky yarn (Bernat Softee Chunky).
# The rod sits at the recommended interior point of the YuMi left arm's wrapping region
# (notes/reachability.md: x 0.45, z 0.40 m) with its free end at y = +0.02 m, so the left wrist
# passes beyond that end during the spiral (docs/design-notes.md: every (R, L') collides on a rod
# that extends under the wrist); the camera faces the wrapping zone and the robot as in the paper's
# Fig. 2, aimed low enough to see the active section down to the grasp point (~0.2 m below the rod).
name: rod1_rope1
seed: 1
rod: {radius_mm: 21, length_mm: 120, color_rgb: [40, 70, 200], center_m: [0.45, -0.04, 0.40], rpy_deg: [0, 0, 0]}
rope: {preset: yarn_light, prewraps: 0}
camera: {model: d415, width: 1280, height: 720, position_m: [1.05, -0.03, 0.46], look_at_m: [0.45, -0.03, 0.34], noise: d415}
controller: {}
