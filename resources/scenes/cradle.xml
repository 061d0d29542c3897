<?xml version="1.0"?>
<!-- Newton's cradle of report 5.2.3: two 0.1 m cubes moving along x (their CoM positions
     are the two MassSpringDamper FMUs' x, their orientation stays the identity). Body 1 is
     the block on the spring, at rest at x = 0; body 2 is the free block. -->
<scene name="cradle">
  <body index="1" name="spring_block">
    <box size="0.1 0.1 0.1"/>
  </body>
  <body index="2" name="free_block">
    <box size="0.1 0.1 0.1"/>
  </body>
</scene>
