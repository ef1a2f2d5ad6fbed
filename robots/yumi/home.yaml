# YuMi's home configuration [rad]: arms folded down in front of the body, clear of the rod and
# of each other. The simulator starts there, the planner seeds the first IK query there and
# keeps the right arm there as a collision body. Left from the previous sim default; right
# mirrored on joints 1 and 7.
yumi_joint_1_l: -1.4069
yumi_joint_2_l: -2.0969
yumi_joint_7_l: 0.7069
yumi_joint_3_l: 0.2969
yumi_joint_4_l: 0.0
yumi_joint_5_l: 0.0
yumi_joint_6_l: 0.0
yumi_joint_1_r: 1.4069
yumi_joint_2_r: -2.0969
yumi_joint_7_r: -0.7069
yumi_joint_3_r: 0.2969
yumi_joint_4_r: 0.0
yumi_joint_5_r: 0.0
yumi_joint_6_r: 0.0
