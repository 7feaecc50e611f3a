<!-- The paper's Example 2 finger (Li, Zhang & Zhang, figure 5) with FIXED tendons:
     tendon length L_i = sum_j coef_ij q_j, so MuJoCo's tendon Jacobian is the
     constant coef and the structure matrix (pull-in speed per joint speed) is
     A = -coef. The coefficients below are minus the paper's A, to 17 digits:
         s1 [ 3*sqrt(6)/4        0         0 ]
         s2 [  -sqrt(6)/4   sqrt(3)        0 ]
         s3 [  -sqrt(6)/4  -sqrt(3)/2    3/2 ]
         s4 [  -sqrt(6)/4  -sqrt(3)/2   -3/2 ]
     Kinematics as in paper_example2_spatial.xml (units mm, s): j1 abduction about
     z, links l1 = 10/sqrt(2), l2 = 10, l3 = 10/sqrt(2), j2 and j3 flexion about -y,
     the site "tip" at the end of link 3; the paper's configuration is (90, 45, 135)
     degrees. -->
<mujoco model="paper_example2_fixed">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0 0 0"/>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="link"><geom type="capsule" size="0.4" rgba="0.8 0.8 0.8 1"/></default>
  </default>
  <worldbody>
    <body name="base">
      <body name="link1">
        <joint name="j1" type="hinge" axis="0 0 1" range="45 135"/>
        <geom class="link" fromto="0 0 0 7.07107 0 0"/>
        <body name="link2" pos="7.071067811865475 0 0">
          <joint name="j2" type="hinge" axis="0 -1 0" range="10 80"/>
          <geom class="link" fromto="0 0 0 10 0 0"/>
          <body name="link3" pos="10.0 0 0">
            <joint name="j3" type="hinge" axis="0 -1 0" range="30 150"/>
            <geom class="link" fromto="0 0 0 7.07107 0 0"/>
            <site name="tip" pos="7.071067811865475 0 0" size="0.15"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="s1">
      <joint joint="j1" coef="-1.8371173070873834"/>
    </fixed>
    <fixed name="s2">
      <joint joint="j1" coef="0.6123724356957945"/>
      <joint joint="j2" coef="-1.7320508075688772"/>
    </fixed>
    <fixed name="s3">
      <joint joint="j1" coef="0.6123724356957945"/>
      <joint joint="j2" coef="0.8660254037844386"/>
      <joint joint="j3" coef="-1.5"/>
    </fixed>
    <fixed name="s4">
      <joint joint="j1" coef="0.6123724356957945"/>
      <joint joint="j2" coef="0.8660254037844386"/>
      <joint joint="j3" coef="1.5"/>
    </fixed>
  </tendon>
</mujoco>
