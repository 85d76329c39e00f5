# The Kitchen scene: fixtures, inspectable regions and cameras. Variants in
# variants/*.yaml place objects into these regions.
name: kitchen
fixtures: fixtures.xml
image: {width: 640, height: 480}
cameras: [front, left, right]
regions:
  countertop: {kind: surface, site: region_countertop, area: [0.2, 0.8]}   # half extents x, y for placements
  D1: {kind: drawer, site: region_D1, area: [0.2, 0.18], height: 0.15, joint: D1_slide, open: 0.38}
  D2: {kind: drawer, site: region_D2, area: [0.2, 0.18], height: 0.15, joint: D2_slide, open: 0.38}
  C1: {kind: cabinet, site: region_C1, area: [0.14, 0.25], joint: C1_hinge, open: 1.7}
  C2: {kind: cabinet, site: region_C2, area: [0.14, 0.25], joint: C2_hinge, open: 1.7}
  B1: {kind: bin, site: region_B1, area: [0.12, 0.12], joint: B1_hinge, open: 1.8}
  place_1: {kind: surface, site: region_place_1, area: [0.15, 0.25]}   # a setting for a bowl and a cup side by side
  place_2: {kind: surface, site: region_place_2, area: [0.15, 0.25]}
