# Paper scenario Rod2 x Rope2 (Ma & Xiao, Table III). Rod2: r = 17 mm, 280 mm long, blue.
# Rope2: heavier chenille yarn (Loops & Threads Chenille Home).
# The rod sits at the recommended interior point of the YuMi left arm's wrapping region
# (notes/reachability.md: x 0.45, z 0.40 m); the camera faces rod and robot as in the paper's Fig. 2.
name: rod2_rope2
seed: 1
rod: {radius_mm: 17, length_mm: 280, color_rgb: [40, 70, 200], center_m: [0.45, 0.02, 0.40], rpy_deg: [0, 0, 0]}
rope: {preset: yarn_heavy, prewraps: 0}
camera: {model: d415, width: 1280, height: 720, position_m: [1.05, 0.02, 0.48], look_at_m: [0.45, 0.02, 0.40], noise: d415}
controller: {}
