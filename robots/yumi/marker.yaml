# The fiducial marker fixed to the robot, used to localise the camera (paper §III-A).
# The simulator draws it from this file and perception composes its detected pose with
# T_link_marker, so both read the same numbers. Marker frame (OpenCV ArUco): origin at the
# marker centre, x right, y up as printed, z out of the face toward the viewer.
dictionary: DICT_4X4_50
id: 23
size_mm: 60            # black square edge; a white quiet zone of one cell surrounds it
parent_link: yumi_body # on the front face of the head box, centred between the arms
xyz_m: [0.0885, 0.0, 0.345]
rpy_deg: [90, 0, 90]
