# Perception: detectors, geometry from segmented depth, association. SI units
# (metres, square metres, radians). Every number here is a ROS parameter of
# the perception node under the same name.
detector: sim                 # sim | yolo_world
min_mask_pixels: 12           # smaller detections carry too little depth to measure
border_margin: 2              # pixels: a detection this close to the image's edge is cut by it, not measured from that view

geometry:
  voxel_leaf: 0.002           # voxel grid of the merged cloud,
  max_points: 1500            #   coarsened until at most this many points remain
  outlier_neighbours: 10      # statistical outlier removal: neighbours considered
  outlier_stddev: 2.5         #   and the distance cut-off in standard deviations
  min_points: 12              # fewer points after filtering: no geometry at all
  max_range: 4.0              # depth beyond this is not used
  depth_noise: 0.001          # depth sensor noise (stddev), for the uncertainty model
  extent_quantile: 0.01       # extents span these quantiles of the points, not the noisy extremes
  rim_band: 0.008             # the top band of an object where a rim is looked for
  opening_percentile: 0.08    # inner rim radius: this quantile of the band's radial distances
  min_cavity_drop: 0.02       # the floor inside a rim must lie at least this far below it
  support_plane_tolerance: 0.006  # RANSAC inlier distance for a top surface
  surface_clearance: 0.003    # mask points this close above the surface around an object belong to the surface
  min_support_fraction: 0.25  # a support top holds at least this fraction of the object's points
  max_above_top_fraction: 0.1  # points above such a plane, up to this fraction, are what stands on it, not the object
  support_cell: 0.01          # grid of the support-area and free-area estimate
  cluster_tolerance: 0.012    # Euclidean clustering: points closer than this are one object
  min_cluster_points: 20      #   and a cluster has at least this many points
  # an extent whose end every view sees only behind something nearer (a bin's
  # wall, another object) by more than occlusion_margin is bounded by how far
  # that hidden space reaches, probed every occlusion_step up to max_hidden_extent
  occlusion_margin: 0.02
  occlusion_step: 0.005
  max_hidden_extent: 0.3

association:
  max_distance: 0.06          # centres closer than this (m, planar) may be one object,
  min_overlap: 0.3            #   and so may footprints sharing this much of the smaller one
  looks_to_dismiss: 2         # looks in a row that see nothing where an object was before it is dismissed as a false detection
  # labels a detector confuses; one object may be reported under any label of its group
  compatible_labels:
    - [cup, mug]
    - [spoon, stirrer]
    - [bowl, plate]
    - [screwdriver, power driver]
    - [side table, coffee table, table]

sim_detector:                 # detections from the simulator's segmentation, degraded
  recall: 0.97                # probability that a visible instance is detected
  recall_per_category: {}     # e.g. {stirrer: 0.9}
  confusion: 0.02             # probability of reporting another label of the instance's group
  score_mean: 0.85
  score_stddev: 0.06
  score_min: 0.35
  mask_jitter: 1              # masks are eroded or dilated by up to this many pixels
  false_positives_per_view: 0.05  # mean number of spurious detections per view
  false_positive_score_mean: 0.32
  # drive recesses (2 mm), screw shanks and holes (4 mm) are far below the
  # depth camera's resolution: the detector recognises a tip's type and size
  # and a fastener's or hole's nominal size, as a fine-grained classifier would
  size_recognition_noise: 0.0001  # stddev of a recognised tip or nominal size
  tip_type_confusion: 0.01    # probability of reporting another drive type

yolo_world:                   # OpenCV DNN on an ONNX export (scripts/yolo_world_for_opencv.py)
  model: ""                   # path of the .onnx file
  classes: ""                 # the model's fixed vocabulary, one class name per line
  input_size: 640
  score_threshold: 0.25
  nms_threshold: 0.45         # boxes come with no mask: depth clustering inside the box makes one
