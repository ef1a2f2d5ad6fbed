# Paper scenario Rod2 x Rope2 (Ma & Xiao, Table III). Rod2: r = 17 mm, 120 mm long, blue,
# cantilevered from a post at its right (-y) end.
# Rope2: heavier chenille yarn (Loops & Threads Chenille Home).
# The rod sits at the recommended interior point of the YuMi left arm's wrapping region
# (notes/reachability.md: x 0.45, z 0.40 m) with its free end at y = +0.02 m, so the left wrist
# passes beyond that end during the spiral (docs/design-notes.md: every (R, L') collides on a rod
# that extends under the wrist); the camera faces the wrapping zone and the robot as in the paper's
# Fig. 2, aimed low enough to see the active section down to the grasp point (~0.2 m below the rod).
name: rod2_rope2
seed: 1
rod: {radius_mm: 17, length_mm: 120, color_rgb: [40, 70, 200], center_m: [0.45, -0.04, 0.40], rpy_deg: [0, 0, 0]}
rope: {preset: yarn_heavy, prewraps: 0}
camera: {model: d415, width: 1280, height: 720, position_m: [1.05, -0.03, 0.46], look_at_m: [0.45, -0.03, 0.34], noise: d415}
controller: {}
