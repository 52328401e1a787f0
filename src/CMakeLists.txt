# SPDX-License-Identifier: MIT
# Modules, in dependency order: each may use only those above it.
#   core      shared vocabulary: transforms, clock, units, errors
#   io        file formats and their readers (YAML helpers, point clouds)
#   shape     fitted shapes: plane, box, superquadrics and their decomposition; surface distances
#   surface   what is known of a touched surface: implicit surface and its uncertainty, free space, meshes
#   hand      the kinematic hand model and forward kinematics (pure Eigen)
#   glove     data glove profiles, sample validation, calibration, glove sources
#   calibration  calibration by touch: glove, band offset and bones from contacts (Ceres)
#   vision    wristband, stereo rig, segmentation, initialization, tracking
#   inventor  Coin3D: Inventor files in and out, 3D models as triangles, scene graphs
#   explore   exploration sessions: the pipeline from glove and tracker to contact points; analysis
#   sim       the simulator: scenarios, operator, glove poses, stereo frames, simulated explorations
#   record    session files: crash-safe recording (SQLite) and playback
#   session   sessions assembled once: recording configurations, replays, incomplete sessions
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(shape)
add_subdirectory(surface)
add_subdirectory(hand)
add_subdirectory(glove)
add_subdirectory(calibration)
add_subdirectory(vision)
add_subdirectory(inventor)
add_subdirectory(explore)
add_subdirectory(sim)
add_subdirectory(record)
add_subdirectory(session)
