<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BitRock" guid="{a2c97537-9df5-0de2-28eb-1174dcad22a6}" description="Bit-rock interaction: cutting + wear-flat friction with the regenerative depth of cut (seed 000 eqs 1-4, 6) or the Spanos torque law (seed 002 eqs 19-25)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="BitRock" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="BitRock" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/h"><BaseUnit m="1" s="-1" factor="0.0002777777777777778"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent"><Real unit="s"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="law" valueReference="1" description="Bit-rock law: 0 = cutting + wear-flat friction with the regenerative depth of cut (seed 000 eqs 1-4, 6), 1 = Spanos torque from weight on bit (seed 002 eqs 19-25)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="delay_source" valueReference="2" description="Source of x1(t - t_n) in eq 6 (law 0): 0 = the FMU's own bottom-hole profile memory, state-dependent delay phi1(t) - phi1(t - t_n) = 2 pi/z; 1 = the FMU's history at the fixed delay t_delay; 2 = the input x_delayed (the master's delay buffer)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="2"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="depth_rule" valueReference="3" description="Surface ahead of the cutter (delay_source 0): 0 = latest, x1 at the latest time phi1 had the value phi1 - 2 pi/z (the paper's eq 6 literally; the master's rule latest); 1 = deepest (default), the deepest x1 of every earlier passage at this angle modulo 2 pi/z, so bounce and back-rotation cut no air (the master's rule extremum, max)" causality="parameter" variability="fixed"><Integer start="1" min="0" max="1"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="kinematics" valueReference="4" description="Bit kinematics: 0 = from the inputs x1, v1, phi1, omega (coupled to TwoMassTool); 1 = prescribed, for standalone use: x1 = x1(t0) + integral of v1 + x_amp sin(2 pi x_freq t), phi1 = phi1(t0) + integral of omega (x1, phi1 inputs give only the start)" causality="parameter" variability="fixed"><Integer start="1" min="0" max="1"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="z" valueReference="5" description="Number of cutters (blades) z (seed 000 eqs 1-4, 6; 4: a small PDC bit, chosen)" causality="parameter" variability="fixed"><Integer start="4" min="1" max="1000"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="r" valueReference="6" description="Bit radius r (seed 000; 0.05 m: the ~3 7/8-in small-sized bit, chosen)" causality="parameter" variability="fixed"><Real start="0.05" unit="m" min="0.001" max="10.0"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="zeta" valueReference="7" description="Cutter orientation factor zeta, normal/tangential cutting force (eq 1; PDC range 0.5-0.8)" causality="parameter" variability="fixed"><Real start="0.6" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="epsilon" valueReference="8" description="Intrinsic specific energy of the rock epsilon (eqs 1-2; medium sandstone)" causality="parameter" variability="fixed"><Real start="50000000.0" unit="Pa" min="0.0" max="10000000000.0"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="l" valueReference="9" description="Wear-flat length of a cutter l (eqs 3-4; chosen)" causality="parameter" variability="fixed"><Real start="0.0005" unit="m" min="0.0" max="0.1"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="sigma" valueReference="10" description="Contact stress under the wear flat sigma (eqs 3-4; of the order of epsilon)" causality="parameter" variability="fixed"><Real start="50000000.0" unit="Pa" min="0.0" max="10000000000.0"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="mu" valueReference="11" description="Wear-flat friction coefficient mu (eq 4)" causality="parameter" variability="fixed"><Real start="0.6" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="xi" valueReference="12" description="Cutter arrangement factor xi (eq 4)" causality="parameter" variability="fixed"><Real start="1.0" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="v_eps_axial" valueReference="13" description="Half-width of the smooth sign(dx1/dt) of eqs 3-4 (0.36 m/h, a tenth of the default feed)" causality="parameter" variability="fixed"><Real start="0.0001" unit="m/s" min="1e-9" max="1.0"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="omega_eps" valueReference="14" description="Half-width of the smooth sign(omega) that makes the torque resist rotation (~1 rpm)" causality="parameter" variability="fixed"><Real start="0.1" unit="rad/s" min="1e-6" max="100.0"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="h_contact" valueReference="15" description="Friction contact ramp: friction rises from 0 at h = 0 to full at h = h_contact" causality="parameter" variability="fixed"><Real start="1e-5" unit="m" min="1e-9" max="0.01"/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="t_delay" valueReference="16" description="Fixed delay t_n for delay_source = 1 (= 2 pi/(z omega) at z = 4, omega = 10 rad/s)" causality="parameter" variability="fixed"><Real start="0.15707963267948966" unit="s" min="1e-6" max="1000.0"/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="profile_bins" valueReference="17" description="Angle cells per cutter pitch of the long-term bottom-hole surface" causality="parameter" variability="fixed"><Integer start="512" min="2" max="1000000"/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="back_reach" valueReference="18" description="Angle kept exactly in the history beyond one pitch, for back-rotation" causality="parameter" variability="fixed"><Real start="1.5707963267948966" unit="rad" min="0.0" max="100.0"/></ScalarVariable>
    <!-- index 20 --><ScalarVariable name="max_samples" valueReference="19" description="Hard cap on the samples of the profile memory (bounded memory when the bit sticks)" causality="parameter" variability="fixed"><Integer start="200000" min="16" max="10000000"/></ScalarVariable>
    <!-- index 21 --><ScalarVariable name="r_h" valueReference="20" description="Bit radius r_h (seed 002 Table 2 '0.1555 mm' read as m: a 12 1/4-in bit)" causality="parameter" variability="fixed"><Real start="0.1555" unit="m" min="0.001" max="10.0"/></ScalarVariable>
    <!-- index 22 --><ScalarVariable name="zeta_spanos" valueReference="21" description="Rock cutting factor zeta of eq 19 (seed 002 Table 2)" causality="parameter" variability="fixed"><Real start="0.01" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 23 --><ScalarVariable name="e1" valueReference="22" description="Coefficient e1 of eq 21, in (m/h)/(N (rad/s)^0.5) (seed 002 Table 2)" causality="parameter" variability="fixed"><Real start="1.57e-5" min="-1.0" max="1.0"/></ScalarVariable>
    <!-- index 24 --><ScalarVariable name="e2" valueReference="23" description="Coefficient e2 of eq 21 (seed 002 Table 2)" causality="parameter" variability="fixed"><Real start="-0.658" unit="m/h" min="-1000.0" max="1000.0"/></ScalarVariable>
    <!-- index 25 --><ScalarVariable name="mu_s" valueReference="24" description="Static friction coefficient mu_s (seed 002 Table 2)" causality="parameter" variability="fixed"><Real start="0.35" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 26 --><ScalarVariable name="mu_d" valueReference="25" description="Dynamic friction coefficient mu_d (seed 002 Table 2)" causality="parameter" variability="fixed"><Real start="0.3" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 27 --><ScalarVariable name="v_s" valueReference="26" description="Stiction speed v_s of mu(omega), eqs 22-25 (not in seed 002; ~1 rpm)" causality="parameter" variability="fixed"><Real start="0.1" unit="rad/s" min="1e-6" max="100.0"/></ScalarVariable>
    <!-- index 28 --><ScalarVariable name="v_d" valueReference="27" description="End of the Stribeck fall v_d of mu(omega), &gt; v_s (not in seed 002; ~10 rpm)" causality="parameter" variability="fixed"><Real start="1.0" unit="rad/s" min="1e-6" max="1000.0"/></ScalarVariable>
    <!-- index 29 --><ScalarVariable name="omega_min" valueReference="28" description="Below this top speed the cut depth delta_c of eq 20 is 0 (guard of Omega -&gt; 0)" causality="parameter" variability="fixed"><Real start="0.001" unit="rad/s" min="1e-9" max="10.0"/></ScalarVariable>
    <!-- index 30 --><ScalarVariable name="x_amp" valueReference="29" description="Amplitude of the axial vibration added to the prescribed x1 (kinematics = 1; 0 gives steady cutting)" causality="parameter" variability="fixed"><Real start="0.00015" unit="m" min="0.0" max="1.0"/></ScalarVariable>
    <!-- index 31 --><ScalarVariable name="x_freq" valueReference="30" description="Frequency of the axial vibration added to the prescribed x1 (kinematics = 1)" causality="parameter" variability="fixed"><Real start="2.0" unit="Hz" min="0.0" max="1000.0"/></ScalarVariable>
    <!-- index 32 --><ScalarVariable name="x1" valueReference="31" description="Bit axial position, positive into the rock (kinematics = 1: only its start value is used)" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 33 --><ScalarVariable name="v1" valueReference="32" description="Bit axial speed dx1/dt (default 3.6 m/h)" causality="input" variability="continuous"><Real start="0.001" unit="m/s"/></ScalarVariable>
    <!-- index 34 --><ScalarVariable name="phi1" valueReference="33" description="Bit angle, unwrapped, positive in the drilling rotation (kinematics = 1: only its start value is used)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 35 --><ScalarVariable name="omega" valueReference="34" description="Bit angular speed dphi1/dt (both laws; default 10 rad/s = 95 rpm)" causality="input" variability="continuous"><Real start="10.0" unit="rad/s"/></ScalarVariable>
    <!-- index 36 --><ScalarVariable name="omega_top" valueReference="35" description="Top-drive speed Omega (Spanos eqs 20-21)" causality="input" variability="continuous"><Real start="10.0" unit="rad/s"/></ScalarVariable>
    <!-- index 37 --><ScalarVariable name="F_w" valueReference="36" description="Weight on bit F_w (Spanos law)" causality="input" variability="continuous"><Real start="100000.0" unit="N"/></ScalarVariable>
    <!-- index 38 --><ScalarVariable name="x_delayed" valueReference="37" description="x1(t - t_n) from the master's delay buffer (delay_source = 2)" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 39 --><ScalarVariable name="x_pres" valueReference="38" description="Prescribed bit position without the vibration, integral of v1 (kinematics = 1)" causality="local" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 40 --><ScalarVariable name="phi_pres" valueReference="39" description="Prescribed bit angle, integral of omega (kinematics = 1)" causality="local" variability="continuous" initial="exact"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 41 --><ScalarVariable name="der(x_pres)" valueReference="40" description="v1 (kinematics = 1), 0 otherwise" causality="local" variability="continuous" initial="calculated"><Real derivative="39" unit="m/s"/></ScalarVariable>
    <!-- index 42 --><ScalarVariable name="der(phi_pres)" valueReference="41" description="omega (kinematics = 1), 0 otherwise" causality="local" variability="continuous" initial="calculated"><Real derivative="40" unit="rad/s"/></ScalarVariable>
    <!-- index 43 --><ScalarVariable name="F_bit" valueReference="42" description="Axial force of the rock on the bit along +x (= -P: negative while drilling); TwoMassTool's F_bit" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 44 --><ScalarVariable name="T_bit" valueReference="43" description="Torque of the rock on the bit along +phi (= -M: negative while drilling forward); TwoMassTool's T_bit" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 45 --><ScalarVariable name="WOB" valueReference="44" description="Weight on bit P &gt;= 0 (seed 000 P = P_c + P_fr; Spanos: F_w)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 46 --><ScalarVariable name="TOB" valueReference="45" description="Torque-on-bit magnitude |M|" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 47 --><ScalarVariable name="P_cut" valueReference="46" description="Cutting force P_c = z r zeta epsilon h (eq 1)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 48 --><ScalarVariable name="P_fric" valueReference="47" description="Wear-flat friction force P_fr times the contact factor (eq 3)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 49 --><ScalarVariable name="M_cut" valueReference="48" description="Cutting torque magnitude (eq 2; Spanos: the cutting term of eq 19)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 50 --><ScalarVariable name="M_fric" valueReference="49" description="Friction torque magnitude (eq 4 times contact; Spanos: the friction term of eq 19)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 51 --><ScalarVariable name="h" valueReference="50" description="Depth of cut per cutter max(0, x1(t) - x1(t - t_n)) (eq 6; 0 for the Spanos law)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 52 --><ScalarVariable name="h_raw" valueReference="51" description="x1(t) - x1(t - t_n) before clamping (negative: off bottom)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 53 --><ScalarVariable name="x_ref" valueReference="52" description="x1(t - t_n): the rock surface ahead of the cutter (= x_bit - h_raw)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 54 --><ScalarVariable name="contact" valueReference="53" description="Friction contact factor 0..1 (Spanos: 1 if F_w &gt; 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 55 --><ScalarVariable name="delta_c" valueReference="54" description="Spanos cut depth per revolution delta_c = 2 pi r_p/Omega (eq 20)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 56 --><ScalarVariable name="ROP" valueReference="55" description="Spanos rate of penetration r_p (eq 21, converted from m/h)" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 57 --><ScalarVariable name="x_bit" valueReference="56" description="Bit axial position used (the input x1, or the prescribed one)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 58 --><ScalarVariable name="v_bit" valueReference="57" description="Bit axial speed used (the input v1, or the prescribed one)" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 59 --><ScalarVariable name="phi_bit" valueReference="58" description="Bit angle used (the input phi1, or the prescribed one)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 60 --><ScalarVariable name="friction_law" valueReference="59" description="Spanos friction curve below v_s (law 1): 0 = cubic onset s(|v|, 0, 0, v_s, mu_s), zero slope at 0 (a loaded bit creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s) through the points of eq 24, slope 1.5 mu_s/v_s at 0 (a stop: static friction up to mu_s)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
    </Outputs>
    <Derivatives>
      <Unknown index="41"/>
      <Unknown index="42"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
