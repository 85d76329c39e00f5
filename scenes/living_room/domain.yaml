# The Living Room scene: fixtures, furniture areas and cameras. Variants place
# seats and tables in the areas and the refreshments on the sideboard or tables.
name: living_room
fixtures: fixtures.xml
image: {width: 640, height: 480}
cameras: [front, left, right]
regions:
  sideboard: {kind: surface, site: region_sideboard, area: [0.18, 0.5]}
  seat_area_left: {kind: floor, site: region_seat_area_left, area: [0.3, 0.2]}
  seat_area_right: {kind: floor, site: region_seat_area_right, area: [0.3, 0.2]}
  left_table_area: {kind: floor, site: region_left_table_area, area: [0.4, 0.25]}
  right_table_area: {kind: floor, site: region_right_table_area, area: [0.4, 0.25]}
  coffee_table_area: {kind: floor, site: region_coffee_table_area, area: [0.4, 0.4]}
