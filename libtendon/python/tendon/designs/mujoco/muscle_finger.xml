<!-- A small muscle-driven finger for libtendon's limits path, built like the paper's
     Example 2 finger: n = 3 joints (MCP abduction about z, then MCP flexion and PIP
     flexion about -y, positive angles flexing toward +z, the palmar side), m = 5
     muscles on spatial tendons. SI units: m, s, N. The fingertip site is "fingertip"
     (the distal phalanx is fused to the middle one).

     Each tendon wraps one cylinder per joint it crosses, coaxial with the joint, the
     way paper_example2_spatial.xml routes its tendons (sites in the pulley's plane,
     a sidesite on the side it winds), so its moment arms are the radii at every
     posture in the ranges: A = -dL/dq is constant,
                              abduction  flexion    PIP   (m)
         flexor_profundus        0.002    0.010    0.006
         flexor_superficialis   -0.002    0.009    0.005
         extensor                0.001   -0.012   -0.006
         radial_interosseous     0.007    0.003    0
         ulnar_interosseous     -0.007    0.003    0
     rank 3, with a strictly positive tension vector (about (1, 1, 1.83, 0.37, 0.63)).
     The straight finger (qpos0) is a singular posture; (0, 40, 50) degrees, the
     middle of the ranges, is not.

     The muscles give the limits tendon.from_mujoco reads: FP and EX have force="-1",
     so their peak force is scale / acc0 (acc0 computed by MuJoCo at qpos0: about
     50 N and 30 N here); FS, RI and UI give it directly. RI has its own operating
     range (0.6, 1.2), EX its own vmax (2 optimal lengths per second), UI its
     lengthrange; MuJoCo's compiler computes the others' lengthrange. -->
<mujoco model="muscle_finger">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0 0 0"/>
  <default>
    <geom contype="0" conaffinity="0" density="1100"/>
    <default class="bone"><geom type="capsule" size="0.006" rgba="0.9 0.88 0.8 1"/></default>
    <default class="pulley"><geom type="cylinder" rgba="0.5 0.5 0.9 0.4"/></default>
    <site size="0.0008"/>
    <tendon width="0.0005"/>
    <muscle ctrlrange="0 1"/>
  </default>
  <worldbody>
    <body name="palm">
      <geom class="bone" fromto="-0.07 0 0 -0.008 0 0" size="0.01"/>
      <site name="flexor_profundus_mcp_abduction_in" pos="-0.002 0.002 -0.004"/>
      <site name="flexor_profundus_mcp_abduction_side" pos="0.00282843 0.00282843 -0.004"/>
      <site name="flexor_superficialis_mcp_abduction_in" pos="-0.002 -0.002 -0.002"/>
      <site name="flexor_superficialis_mcp_abduction_side" pos="0.00282843 -0.00282843 -0.002"/>
      <site name="extensor_mcp_abduction_in" pos="-0.001 0.001 0"/>
      <site name="extensor_mcp_abduction_side" pos="0.00141421 0.00141421 0"/>
      <site name="radial_interosseous_mcp_abduction_in" pos="-0.007 0.007 0.002"/>
      <site name="radial_interosseous_mcp_abduction_side" pos="0.00989949 0.00989949 0.002"/>
      <site name="ulnar_interosseous_mcp_abduction_in" pos="-0.007 -0.007 0.004"/>
      <site name="ulnar_interosseous_mcp_abduction_side" pos="0.00989949 -0.00989949 0.004"/>
      <body name="knuckle" pos="0 0 0">
        <joint name="mcp_abduction" axis="0 0 1" range="-20 20"/>
        <geom class="bone" fromto="0 0 0 0.005 0 0"/>
        <geom name="mcp_abduction_pulley_flexor_profundus" class="pulley" pos="0 0 -0.004" size="0.002 0.0008"/>
        <geom name="mcp_abduction_pulley_flexor_superficialis" class="pulley" pos="0 0 -0.002" size="0.002 0.0008"/>
        <geom name="mcp_abduction_pulley_extensor" class="pulley" pos="0 0 0" size="0.001 0.0008"/>
        <geom name="mcp_abduction_pulley_radial_interosseous" class="pulley" pos="0 0 0.002" size="0.007 0.0008"/>
        <geom name="mcp_abduction_pulley_ulnar_interosseous" class="pulley" pos="0 0 0.004" size="0.007 0.0008"/>
        <site name="flexor_profundus_mcp_abduction_out" pos="0.002 -0.002 -0.004"/>
        <site name="flexor_profundus_mcp_flexion_in" pos="-0.005 -0.004 0.01"/>
        <site name="flexor_profundus_mcp_flexion_side" pos="0.0191421 -0.004 0.0141421"/>
        <site name="flexor_superficialis_mcp_abduction_out" pos="0.002 0.002 -0.002"/>
        <site name="flexor_superficialis_mcp_flexion_in" pos="-0.004 -0.002 0.009"/>
        <site name="flexor_superficialis_mcp_flexion_side" pos="0.0177279 -0.002 0.0127279"/>
        <site name="extensor_mcp_abduction_out" pos="0.001 -0.001 0"/>
        <site name="extensor_mcp_flexion_in" pos="-0.007 0 -0.012"/>
        <site name="extensor_mcp_flexion_side" pos="0.0219706 0 -0.0169706"/>
        <site name="radial_interosseous_mcp_abduction_out" pos="0.007 -0.007 0.002"/>
        <site name="radial_interosseous_mcp_flexion_in" pos="0.002 0.002 0.003"/>
        <site name="radial_interosseous_mcp_flexion_side" pos="0.00924264 0.002 0.00424264"/>
        <site name="ulnar_interosseous_mcp_abduction_out" pos="0.007 0.007 0.004"/>
        <site name="ulnar_interosseous_mcp_flexion_in" pos="0.002 0.004 0.003"/>
        <site name="ulnar_interosseous_mcp_flexion_side" pos="0.00924264 0.004 0.00424264"/>
        <body name="proximal" pos="0.005 0 0">
          <joint name="mcp_flexion" axis="0 -1 0" range="-10 90"/>
          <geom class="bone" fromto="0 0 0 0.045 0 0"/>
          <geom name="mcp_flexion_pulley_flexor_profundus" class="pulley" pos="0 -0.004 0" zaxis="0 1 0" size="0.01 0.0008"/>
          <geom name="mcp_flexion_pulley_flexor_superficialis" class="pulley" pos="0 -0.002 0" zaxis="0 1 0" size="0.009 0.0008"/>
          <geom name="mcp_flexion_pulley_extensor" class="pulley" pos="0 0 0" zaxis="0 1 0" size="0.012 0.0008"/>
          <geom name="mcp_flexion_pulley_radial_interosseous" class="pulley" pos="0 0.002 0" zaxis="0 1 0" size="0.003 0.0008"/>
          <geom name="mcp_flexion_pulley_ulnar_interosseous" class="pulley" pos="0 0.004 0" zaxis="0 1 0" size="0.003 0.0008"/>
          <site name="flexor_profundus_mcp_flexion_out" pos="0.00123257 -0.004 -0.0140883"/>
          <site name="flexor_profundus_pip_in" pos="0.039 -0.004 0.006"/>
          <site name="flexor_profundus_pip_side" pos="0.0534853 -0.004 0.00848528"/>
          <site name="flexor_superficialis_mcp_flexion_out" pos="0.00110931 -0.002 -0.0126795"/>
          <site name="flexor_superficialis_pip_in" pos="0.04 -0.002 0.005"/>
          <site name="flexor_superficialis_pip_side" pos="0.0520711 -0.002 0.00707107"/>
          <site name="extensor_mcp_flexion_out" pos="0.016906 0 0.00147908"/>
          <site name="extensor_pip_in" pos="0.039 0 -0.006"/>
          <site name="extensor_pip_side" pos="0.0534853 0 -0.00848528"/>
          <site name="radial_interosseous_mcp_flexion_out" pos="0.000369771 0.002 -0.0042265"/>
          <site name="ulnar_interosseous_mcp_flexion_out" pos="0.000369771 0.004 -0.0042265"/>
          <body name="middle" pos="0.045 0 0">
            <joint name="pip" axis="0 -1 0" range="0 100"/>
            <geom class="bone" fromto="0 0 0 0.03 0 0"/>
            <geom name="pip_pulley_flexor_profundus" class="pulley" pos="0 -0.004 0" zaxis="0 1 0" size="0.006 0.0008"/>
            <geom name="pip_pulley_flexor_superficialis" class="pulley" pos="0 -0.002 0" zaxis="0 1 0" size="0.005 0.0008"/>
            <geom name="pip_pulley_extensor" class="pulley" pos="0 0 0" zaxis="0 1 0" size="0.006 0.0008"/>
            <site name="flexor_profundus_pip_out" pos="-0.000739541 -0.004 -0.00845299"/>
            <site name="flexor_superficialis_pip_out" pos="-0.000616284 -0.002 -0.00704416"/>
            <site name="extensor_pip_out" pos="0.00845299 0 -0.000739541"/>
            <site name="fingertip" pos="0.03 0 0" size="0.002"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="flexor_profundus">
      <site site="flexor_profundus_mcp_abduction_in"/>
      <geom geom="mcp_abduction_pulley_flexor_profundus" sidesite="flexor_profundus_mcp_abduction_side"/>
      <site site="flexor_profundus_mcp_abduction_out"/>
      <site site="flexor_profundus_mcp_flexion_in"/>
      <geom geom="mcp_flexion_pulley_flexor_profundus" sidesite="flexor_profundus_mcp_flexion_side"/>
      <site site="flexor_profundus_mcp_flexion_out"/>
      <site site="flexor_profundus_pip_in"/>
      <geom geom="pip_pulley_flexor_profundus" sidesite="flexor_profundus_pip_side"/>
      <site site="flexor_profundus_pip_out"/>
    </spatial>
    <spatial name="flexor_superficialis">
      <site site="flexor_superficialis_mcp_abduction_in"/>
      <geom geom="mcp_abduction_pulley_flexor_superficialis" sidesite="flexor_superficialis_mcp_abduction_side"/>
      <site site="flexor_superficialis_mcp_abduction_out"/>
      <site site="flexor_superficialis_mcp_flexion_in"/>
      <geom geom="mcp_flexion_pulley_flexor_superficialis" sidesite="flexor_superficialis_mcp_flexion_side"/>
      <site site="flexor_superficialis_mcp_flexion_out"/>
      <site site="flexor_superficialis_pip_in"/>
      <geom geom="pip_pulley_flexor_superficialis" sidesite="flexor_superficialis_pip_side"/>
      <site site="flexor_superficialis_pip_out"/>
    </spatial>
    <spatial name="extensor">
      <site site="extensor_mcp_abduction_in"/>
      <geom geom="mcp_abduction_pulley_extensor" sidesite="extensor_mcp_abduction_side"/>
      <site site="extensor_mcp_abduction_out"/>
      <site site="extensor_mcp_flexion_in"/>
      <geom geom="mcp_flexion_pulley_extensor" sidesite="extensor_mcp_flexion_side"/>
      <site site="extensor_mcp_flexion_out"/>
      <site site="extensor_pip_in"/>
      <geom geom="pip_pulley_extensor" sidesite="extensor_pip_side"/>
      <site site="extensor_pip_out"/>
    </spatial>
    <spatial name="radial_interosseous">
      <site site="radial_interosseous_mcp_abduction_in"/>
      <geom geom="mcp_abduction_pulley_radial_interosseous" sidesite="radial_interosseous_mcp_abduction_side"/>
      <site site="radial_interosseous_mcp_abduction_out"/>
      <site site="radial_interosseous_mcp_flexion_in"/>
      <geom geom="mcp_flexion_pulley_radial_interosseous" sidesite="radial_interosseous_mcp_flexion_side"/>
      <site site="radial_interosseous_mcp_flexion_out"/>
    </spatial>
    <spatial name="ulnar_interosseous">
      <site site="ulnar_interosseous_mcp_abduction_in"/>
      <geom geom="mcp_abduction_pulley_ulnar_interosseous" sidesite="ulnar_interosseous_mcp_abduction_side"/>
      <site site="ulnar_interosseous_mcp_abduction_out"/>
      <site site="ulnar_interosseous_mcp_flexion_in"/>
      <geom geom="mcp_flexion_pulley_ulnar_interosseous" sidesite="ulnar_interosseous_mcp_flexion_side"/>
      <site site="ulnar_interosseous_mcp_flexion_out"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="FP" tendon="flexor_profundus" force="-1" scale="290000"/>
    <muscle name="FS" tendon="flexor_superficialis" force="45"/>
    <muscle name="EX" tendon="extensor" force="-1" scale="155000" vmax="2"/>
    <muscle name="RI" tendon="radial_interosseous" force="20" range="0.6 1.2"/>
    <muscle name="UI" tendon="ulnar_interosseous" force="15" lengthrange="0.0365 0.0467"/>
  </actuator>
</mujoco>
