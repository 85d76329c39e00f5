# The Workshop scene: fixtures, inspectable regions and cameras. Variants in
# variants/*.yaml place drivers, screws, the workpiece and distractors.
name: workshop
fixtures: fixtures.xml
image: {width: 640, height: 480}
cameras: [front, left, right]
regions:
  workbench: {kind: surface, site: region_workbench, area: [0.25, 0.7], fixture: {category: workbench, geoms: workbench_}}
  left_drawer: {kind: drawer, site: region_left_drawer, area: [0.2, 0.18], height: 0.15, joint: left_drawer_slide, open: 0.38}
  right_drawer: {kind: drawer, site: region_right_drawer, area: [0.2, 0.18], height: 0.15, joint: right_drawer_slide, open: 0.38}
  tool_cabinet: {kind: cabinet, site: region_tool_cabinet, area: [0.14, 0.3], joint: tool_cabinet_hinge, open: 1.7}
