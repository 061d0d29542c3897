<?xml version="1.0"?>
<!-- The KUKA LWR 4+ next to a table: the arm's seven moving links are bodies 1..7 (the
     arm FMU's link[1..7]), with the collision shapes of its URDF; its base is an obstacle.
     The table top is 0.30 m high, 0.25 m in front of the base (+x): the arm, falling forward
     about joint 2 (0.31 m above the floor), comes to rest lying on it. -->
<scene name="lwr_table">
  <robot description="../kuka_lwr4plus.urdf" first_body="1"/>
  <!-- Link 6, the wrist, is only 78 mm long: the shapes of links 5 and 7 overlap by 17 mm at
       every pose (they meet around joint 6), so this pair is left out like the neighbours. -->
  <ignore first="lwr_5_link" second="lwr_7_link"/>
  <obstacle name="table">
    <!-- top 0.80 x 1.20 m, 0.04 m thick, its upper face at z = 0.30 m -->
    <box size="0.80 1.20 0.04" xyz="0.65 0 0.28"/>
  </obstacle>
  <obstacle name="floor">
    <plane xyz="0 0 0" normal="0 0 1"/>
  </obstacle>
</scene>
