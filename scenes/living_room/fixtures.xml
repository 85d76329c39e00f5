<!-- Living-room fixtures, included in <worldbody>: the floor, a television on
     its stand, a sideboard where the refreshments wait, and the three fixed
     scene cameras. Seats and tables vary per variant and are objects. Floor
     areas ("region_<id>" sites) say where each piece of furniture stands. -->
<mujocoinclude>
  <geom name="floor" type="plane" size="6 6 0.1" rgba="0.72 0.66 0.58 1"/>
  <light name="ceiling" pos="1 0 3" dir="0 0 -1" diffuse="0.7 0.7 0.7" directional="true"/>
  <light name="fill" pos="-1 0 2.5" dir="0.6 0 -0.8" diffuse="0.3 0.3 0.3" directional="true"/>
  <camera name="front" pos="-0.4 0 2.1" xyaxes="0 -1 0 0.7 0 0.714" fovy="75"/>
  <camera name="left" pos="1.0 2.4 2.0" xyaxes="-1 0 0 0 -0.6 0.8" fovy="70"/>
  <camera name="right" pos="1.0 -2.4 2.0" xyaxes="1 0 0 0 0.6 0.8" fovy="70"/>

  <!-- The television faces the seats (-x). -->
  <geom name="tv_stand" type="box" size="0.2 0.6 0.25" pos="3.2 0 0.25" rgba="0.25 0.22 0.2 1"/>
  <geom name="tv_screen" type="box" size="0.03 0.55 0.33" pos="3.2 0 0.85" rgba="0.05 0.05 0.06 1"/>

  <!-- The sideboard beside the robot, where cups, plates and the remote start. -->
  <geom name="sideboard" type="box" size="0.25 0.6 0.42" pos="0.2 -1.1 0.42" rgba="0.5 0.38 0.28 1"/>
  <site name="region_sideboard" pos="0.2 -1.1 0.84" size="0.01"/>

  <site name="region_seat_area_left" pos="1.3 0.6 0" size="0.01"/>
  <site name="region_seat_area_right" pos="1.3 -0.6 0" size="0.01"/>
  <site name="region_left_table_area" pos="1.3 1.3 0" size="0.01"/>
  <site name="region_right_table_area" pos="1.3 -1.3 0" size="0.01"/>
  <site name="region_coffee_table_area" pos="2.05 0 0" size="0.01"/>
</mujocoinclude>
