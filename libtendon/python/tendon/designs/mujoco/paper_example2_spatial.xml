<!-- The paper's Example 2 finger (Li, Zhang & Zhang, figure 5) with SPATIAL tendons
     over pulleys, so that MuJoCo's tendon Jacobian reproduces the paper's structure
     matrix A exactly (A = -ten_J on the three joints, at every posture in the ranges).
     Units: mm, s; angles in degrees below, radians in qpos.

     Kinematics (as tendon.finger3_jacobian): j1 abduction about the base z axis, then
     links l1 = 10/sqrt(2), l2 = 10, l3 = 10/sqrt(2) along each body's x axis, j2 and j3
     flexion about -y (positive angles lift the tip toward +z); the site "tip" is at
     the end of link 3. The paper's configuration is (90, 45, 135) degrees.

     Structure matrix (rows s1..s4, columns j1..j3), pull-in speed per joint speed:
         s1 [ 3*sqrt(6)/4        0         0 ]
         s2 [  -sqrt(6)/4   sqrt(3)        0 ]
         s3 [  -sqrt(6)/4  -sqrt(3)/2    3/2 ]
         s4 [  -sqrt(6)/4  -sqrt(3)/2   -3/2 ]

     Pulley geometry. Every non-zero entry A[i][j] is one pulley: a cylinder
     "pulley_j<j>_s<i>" of radius |A[i][j]| (written to 17 digits), coaxial with joint
     j, on the joint's child body. Each tendon has its own pulleys, stacked along the
     axis (z = -0.9, -0.3, 0.3, 0.9 at j1; y = -0.6, 0, 0.6 at j2; y = -0.3, 0.3 at j3),
     and the two sites it runs between at that joint ("..._in" on the parent body,
     "..._out" on the child) lie in the plane of its pulley, perpendicular to the axis.
     The path site - pulley - site then has moment arm exactly the radius about the
     joint: the segments leaving the tangent points are perpendicular to the axis
     (MuJoCo's cylinder wrap stays in the plane when both sites are at the same
     height along the axis), at distance R from it, and turning the child turns the
     child's tangent point with it, changing the wrapped arc by R per radian.

     In the plane of a pulley (coordinates (u, w) about the joint, the axis toward
     the viewer, positive angles counter-clockwise, R the radius):
       A > 0: the tendon arrives from the parent at (-R, R), tangent at the top, and
              winds clockwise (pulling it turns the joint positively); it leaves the
              pulley at the child's angle -q_mid and runs R along the tangent to the
              "_out" site; the sidesite (parent) is at angle 45 degrees, 2R out.
       A < 0: it arrives at (-R, -R), tangent at the bottom, and winds counter-
              clockwise; it leaves at the child's angle -q_mid; sidesite at -45 degrees.
     q_mid is the middle of the joint's range (90, 45, 90 degrees), where the wrapped
     arc is 90 degrees; over the whole range it stays between 30 and 150 degrees,
     so the straight segment from site to site always cuts the pulley and the
     sidesite's side is the only choice: the tendon never leaves its pulley. Between
     two joints a tendon runs from one "_out" site to the next "_in" site on the same
     body, which moves neither with the joint before nor with the one after. -->
<mujoco model="paper_example2_spatial">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0 0 0"/>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="link"><geom type="capsule" size="0.4" rgba="0.8 0.8 0.8 1"/></default>
    <default class="pulley"><geom type="cylinder" rgba="0.9 0.6 0.2 0.6"/></default>
    <site size="0.08"/>
  </default>
  <worldbody>
    <body name="base">
      <site name="s1_j1_in" pos="-1.83712 1.83712 -0.9"/>
      <site name="s1_j1_side" pos="2.59808 2.59808 -0.9"/>
      <site name="s2_j1_in" pos="-0.612372 -0.612372 -0.3"/>
      <site name="s2_j1_side" pos="0.866025 -0.866025 -0.3"/>
      <site name="s3_j1_in" pos="-0.612372 -0.612372 0.3"/>
      <site name="s3_j1_side" pos="0.866025 -0.866025 0.3"/>
      <site name="s4_j1_in" pos="-0.612372 -0.612372 0.9"/>
      <site name="s4_j1_side" pos="0.866025 -0.866025 0.9"/>
      <body name="link1">
        <joint name="j1" type="hinge" axis="0 0 1" range="45 135"/>
        <geom class="link" fromto="0 0 0 7.07107 0 0"/>
        <geom name="pulley_j1_s1" class="pulley" pos="0 0 -0.9" size="1.8371173070873834 0.2"/>  <!-- 3*sqrt(6)/4 -->
        <geom name="pulley_j1_s2" class="pulley" pos="0 0 -0.3" size="0.6123724356957945 0.2"/>  <!-- sqrt(6)/4 -->
        <geom name="pulley_j1_s3" class="pulley" pos="0 0 0.3" size="0.6123724356957945 0.2"/>  <!-- sqrt(6)/4 -->
        <geom name="pulley_j1_s4" class="pulley" pos="0 0 0.9" size="0.6123724356957945 0.2"/>  <!-- sqrt(6)/4 -->
        <site name="s1_j1_out" pos="-1.83712 -1.83712 -0.9"/>
        <site name="s2_j1_out" pos="0.612372 -0.612372 -0.3"/>
        <site name="s2_j2_in" pos="5.33902 -0.6 1.73205"/>
        <site name="s2_j2_side" pos="9.52056 -0.6 2.44949"/>
        <site name="s3_j1_out" pos="0.612372 -0.612372 0.3"/>
        <site name="s3_j2_in" pos="6.20504 0 -0.866025"/>
        <site name="s3_j2_side" pos="8.29581 0 -1.22474"/>
        <site name="s4_j1_out" pos="0.612372 -0.612372 0.9"/>
        <site name="s4_j2_in" pos="6.20504 0.6 -0.866025"/>
        <site name="s4_j2_side" pos="8.29581 0.6 -1.22474"/>
        <body name="link2" pos="7.071067811865475 0 0">
          <joint name="j2" type="hinge" axis="0 -1 0" range="10 80"/>
          <geom class="link" fromto="0 0 0 10 0 0"/>
          <geom name="pulley_j2_s2" class="pulley" pos="0 -0.6 0" zaxis="0 1 0" size="1.7320508075688772 0.2"/>  <!-- sqrt(3) -->
          <geom name="pulley_j2_s3" class="pulley" pos="0 0 0" zaxis="0 1 0" size="0.8660254037844386 0.2"/>  <!-- sqrt(3)/2 -->
          <geom name="pulley_j2_s4" class="pulley" pos="0 0.6 0" zaxis="0 1 0" size="0.8660254037844386 0.2"/>  <!-- sqrt(3)/2 -->
          <site name="s2_j2_out" pos="0 -0.6 -2.44949"/>
          <site name="s3_j2_out" pos="1.22474 0 0"/>
          <site name="s3_j3_in" pos="8.5 -0.3 1.5"/>
          <site name="s3_j3_side" pos="12.1213 -0.3 2.12132"/>
          <site name="s4_j2_out" pos="1.22474 0.6 0"/>
          <site name="s4_j3_in" pos="8.5 0.3 -1.5"/>
          <site name="s4_j3_side" pos="12.1213 0.3 -2.12132"/>
          <body name="link3" pos="10.0 0 0">
            <joint name="j3" type="hinge" axis="0 -1 0" range="30 150"/>
            <geom class="link" fromto="0 0 0 7.07107 0 0"/>
            <geom name="pulley_j3_s3" class="pulley" pos="0 -0.3 0" zaxis="0 1 0" size="1.5 0.2"/>  <!-- 3/2 -->
            <geom name="pulley_j3_s4" class="pulley" pos="0 0.3 0" zaxis="0 1 0" size="1.5 0.2"/>  <!-- 3/2 -->
            <site name="s3_j3_out" pos="-1.5 -0.3 -1.5"/>
            <site name="s4_j3_out" pos="1.5 0.3 -1.5"/>
            <site name="tip" pos="7.071067811865475 0 0" size="0.15"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="s1" width="0.05">
      <site site="s1_j1_in"/>
      <geom geom="pulley_j1_s1" sidesite="s1_j1_side"/>
      <site site="s1_j1_out"/>
    </spatial>
    <spatial name="s2" width="0.05">
      <site site="s2_j1_in"/>
      <geom geom="pulley_j1_s2" sidesite="s2_j1_side"/>
      <site site="s2_j1_out"/>
      <site site="s2_j2_in"/>
      <geom geom="pulley_j2_s2" sidesite="s2_j2_side"/>
      <site site="s2_j2_out"/>
    </spatial>
    <spatial name="s3" width="0.05">
      <site site="s3_j1_in"/>
      <geom geom="pulley_j1_s3" sidesite="s3_j1_side"/>
      <site site="s3_j1_out"/>
      <site site="s3_j2_in"/>
      <geom geom="pulley_j2_s3" sidesite="s3_j2_side"/>
      <site site="s3_j2_out"/>
      <site site="s3_j3_in"/>
      <geom geom="pulley_j3_s3" sidesite="s3_j3_side"/>
      <site site="s3_j3_out"/>
    </spatial>
    <spatial name="s4" width="0.05">
      <site site="s4_j1_in"/>
      <geom geom="pulley_j1_s4" sidesite="s4_j1_side"/>
      <site site="s4_j1_out"/>
      <site site="s4_j2_in"/>
      <geom geom="pulley_j2_s4" sidesite="s4_j2_side"/>
      <site site="s4_j2_out"/>
      <site site="s4_j3_in"/>
      <geom geom="pulley_j3_s4" sidesite="s4_j3_side"/>
      <site site="s4_j3_out"/>
    </spatial>
  </tendon>
</mujoco>
