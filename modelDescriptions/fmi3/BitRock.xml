<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BitRock" instantiationToken="{f053b810-2b2a-3f2f-12f2-1fad3e51d76a}" description="Bit-rock interaction: cutting + wear-flat friction with the regenerative depth of cut (seed 000 eqs 1-4, 6) or the Spanos torque law (seed 002 eqs 19-25)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="BitRock" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="BitRock" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/s"><BaseUnit kg="1" m="1" s="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/h"><BaseUnit m="1" s="-1" factor="0.0002777777777777778"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s/s"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s/s"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N/s" unit="N/s"/>
    <Float64Type name="Pa" unit="Pa"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/h" unit="m/h"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s/s" unit="m/s/s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s/s" unit="rad/s/s"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Int32 name="law" valueReference="1" description="Bit-rock law: 0 = cutting + wear-flat friction with the regenerative depth of cut (seed 000 eqs 1-4, 6), 1 = Spanos torque from weight on bit (seed 002 eqs 19-25)" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Int32 name="delay_source" valueReference="2" description="Source of x1(t - t_n) in eq 6 (law 0): 0 = the FMU's own bottom-hole profile memory, state-dependent delay phi1(t) - phi1(t - t_n) = 2 pi/z; 1 = the FMU's history at the fixed delay t_delay; 2 = the input x_delayed (the master's delay buffer)" causality="parameter" variability="fixed" start="0" min="0" max="2"/>
    <Int32 name="depth_rule" valueReference="3" description="Surface ahead of the cutter (delay_source 0): 0 = latest, x1 at the latest time phi1 had the value phi1 - 2 pi/z (the paper's eq 6 literally; the master's rule latest); 1 = deepest (default), the deepest x1 of every earlier passage at this angle modulo 2 pi/z, so bounce and back-rotation cut no air (the master's rule extremum, max)" causality="parameter" variability="fixed" start="1" min="0" max="1"/>
    <Int32 name="kinematics" valueReference="4" description="Bit kinematics: 0 = from the inputs x1, v1, phi1, omega (coupled to TwoMassTool); 1 = prescribed, for standalone use: x1 = x1(t0) + integral of v1 + x_amp sin(2 pi x_freq t), phi1 = phi1(t0) + integral of omega (x1, phi1 inputs give only the start)" causality="parameter" variability="fixed" start="1" min="0" max="1"/>
    <Int32 name="z" valueReference="5" description="Number of cutters (blades) z (seed 000 eqs 1-4, 6; 4: a small PDC bit, chosen)" causality="parameter" variability="fixed" start="4" min="1" max="1000"/>
    <Float64 name="r" valueReference="6" description="Bit radius r (seed 000; 0.05 m: the ~3 7/8-in small-sized bit, chosen)" causality="parameter" variability="fixed" start="0.05" declaredType="m" min="0.001" max="10.0"/>
    <Float64 name="zeta" valueReference="7" description="Cutter orientation factor zeta, normal/tangential cutting force (eq 1; PDC range 0.5-0.8)" causality="parameter" variability="fixed" start="0.6" min="0.0" max="10.0"/>
    <Float64 name="epsilon" valueReference="8" description="Intrinsic specific energy of the rock epsilon (eqs 1-2; medium sandstone)" causality="parameter" variability="fixed" start="50000000.0" declaredType="Pa" min="0.0" max="10000000000.0"/>
    <Float64 name="l" valueReference="9" description="Wear-flat length of a cutter l (eqs 3-4; chosen)" causality="parameter" variability="fixed" start="0.0005" declaredType="m" min="0.0" max="0.1"/>
    <Float64 name="sigma" valueReference="10" description="Contact stress under the wear flat sigma (eqs 3-4; of the order of epsilon)" causality="parameter" variability="fixed" start="50000000.0" declaredType="Pa" min="0.0" max="10000000000.0"/>
    <Float64 name="mu" valueReference="11" description="Wear-flat friction coefficient mu (eq 4)" causality="parameter" variability="fixed" start="0.6" min="0.0" max="10.0"/>
    <Float64 name="xi" valueReference="12" description="Cutter arrangement factor xi (eq 4)" causality="parameter" variability="fixed" start="1.0" min="0.0" max="10.0"/>
    <Float64 name="v_eps_axial" valueReference="13" description="Half-width of the smooth sign(dx1/dt) of eqs 3-4 (0.36 m/h, a tenth of the default feed)" causality="parameter" variability="fixed" start="0.0001" declaredType="m/s" min="1e-9" max="1.0"/>
    <Float64 name="omega_eps" valueReference="14" description="Half-width of the smooth sign(omega) that makes the torque resist rotation (~1 rpm)" causality="parameter" variability="fixed" start="0.1" declaredType="rad/s" min="1e-6" max="100.0"/>
    <Float64 name="h_contact" valueReference="15" description="Friction contact ramp: friction rises from 0 at h = 0 to full at h = h_contact" causality="parameter" variability="fixed" start="1e-5" declaredType="m" min="1e-9" max="0.01"/>
    <Float64 name="t_delay" valueReference="16" description="Fixed delay t_n for delay_source = 1 (= 2 pi/(z omega) at z = 4, omega = 10 rad/s)" causality="parameter" variability="fixed" start="0.15707963267948966" declaredType="s" min="1e-6" max="1000.0"/>
    <Int32 name="profile_bins" valueReference="17" description="Angle cells per cutter pitch of the long-term bottom-hole surface" causality="parameter" variability="fixed" start="512" min="2" max="1000000"/>
    <Float64 name="back_reach" valueReference="18" description="Angle kept exactly in the history beyond one pitch, for back-rotation" causality="parameter" variability="fixed" start="1.5707963267948966" declaredType="rad" min="0.0" max="100.0"/>
    <Int32 name="max_samples" valueReference="19" description="Hard cap on the samples of the profile memory (bounded memory when the bit sticks)" causality="parameter" variability="fixed" start="200000" min="16" max="10000000"/>
    <Float64 name="r_h" valueReference="20" description="Bit radius r_h (seed 002 Table 2 '0.1555 mm' read as m: a 12 1/4-in bit)" causality="parameter" variability="fixed" start="0.1555" declaredType="m" min="0.001" max="10.0"/>
    <Float64 name="zeta_spanos" valueReference="21" description="Rock cutting factor zeta of eq 19 (seed 002 Table 2)" causality="parameter" variability="fixed" start="0.01" min="0.0" max="10.0"/>
    <Float64 name="e1" valueReference="22" description="Coefficient e1 of eq 21, in (m/h)/(N (rad/s)^0.5) (seed 002 Table 2)" causality="parameter" variability="fixed" start="1.57e-5" min="-1.0" max="1.0"/>
    <Float64 name="e2" valueReference="23" description="Coefficient e2 of eq 21 (seed 002 Table 2)" causality="parameter" variability="fixed" start="-0.658" declaredType="m/h" min="-1000.0" max="1000.0"/>
    <Float64 name="mu_s" valueReference="24" description="Static friction coefficient mu_s (seed 002 Table 2)" causality="parameter" variability="fixed" start="0.35" min="0.0" max="10.0"/>
    <Float64 name="mu_d" valueReference="25" description="Dynamic friction coefficient mu_d (seed 002 Table 2)" causality="parameter" variability="fixed" start="0.3" min="0.0" max="10.0"/>
    <Float64 name="v_s" valueReference="26" description="Stiction speed v_s of mu(omega), eqs 22-25 (not in seed 002; ~1 rpm)" causality="parameter" variability="fixed" start="0.1" declaredType="rad/s" min="1e-6" max="100.0"/>
    <Float64 name="v_d" valueReference="27" description="End of the Stribeck fall v_d of mu(omega), &gt; v_s (not in seed 002; ~10 rpm)" causality="parameter" variability="fixed" start="1.0" declaredType="rad/s" min="1e-6" max="1000.0"/>
    <Float64 name="omega_min" valueReference="28" description="Below this top speed the cut depth delta_c of eq 20 is 0 (guard of Omega -&gt; 0)" causality="parameter" variability="fixed" start="0.001" declaredType="rad/s" min="1e-9" max="10.0"/>
    <Float64 name="x_amp" valueReference="29" description="Amplitude of the axial vibration added to the prescribed x1 (kinematics = 1; 0 gives steady cutting)" causality="parameter" variability="fixed" start="0.00015" declaredType="m" min="0.0" max="1.0"/>
    <Float64 name="x_freq" valueReference="30" description="Frequency of the axial vibration added to the prescribed x1 (kinematics = 1)" causality="parameter" variability="fixed" start="2.0" declaredType="Hz" min="0.0" max="1000.0"/>
    <Float64 name="x1" valueReference="31" description="Bit axial position, positive into the rock (kinematics = 1: only its start value is used)" causality="input" variability="continuous" start="0.0" declaredType="m"/>
    <Float64 name="v1" valueReference="32" description="Bit axial speed dx1/dt (default 3.6 m/h)" causality="input" variability="continuous" start="0.001" declaredType="m/s"/>
    <Float64 name="phi1" valueReference="33" description="Bit angle, unwrapped, positive in the drilling rotation (kinematics = 1: only its start value is used)" causality="input" variability="continuous" start="0.0" declaredType="rad"/>
    <Float64 name="omega" valueReference="34" description="Bit angular speed dphi1/dt (both laws; default 10 rad/s = 95 rpm)" causality="input" variability="continuous" start="10.0" declaredType="rad/s"/>
    <Float64 name="omega_top" valueReference="35" description="Top-drive speed Omega (Spanos eqs 20-21)" causality="input" variability="continuous" start="10.0" declaredType="rad/s"/>
    <Float64 name="F_w" valueReference="36" description="Weight on bit F_w (Spanos law)" causality="input" variability="continuous" start="100000.0" declaredType="N"/>
    <Float64 name="x_delayed" valueReference="37" description="x1(t - t_n) from the master's delay buffer (delay_source = 2)" causality="input" variability="continuous" start="0.0" declaredType="m"/>
    <Float64 name="x_pres" valueReference="38" description="Prescribed bit position without the vibration, integral of v1 (kinematics = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="phi_pres" valueReference="39" description="Prescribed bit angle, integral of omega (kinematics = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="der(x_pres)" valueReference="40" description="v1 (kinematics = 1), 0 otherwise" causality="local" variability="continuous" initial="calculated" derivative="38" declaredType="m/s"/>
    <Float64 name="der(phi_pres)" valueReference="41" description="omega (kinematics = 1), 0 otherwise" causality="local" variability="continuous" initial="calculated" derivative="39" declaredType="rad/s"/>
    <Float64 name="F_bit" valueReference="42" description="Axial force of the rock on the bit along +x (= -P: negative while drilling); TwoMassTool's F_bit" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="T_bit" valueReference="43" description="Torque of the rock on the bit along +phi (= -M: negative while drilling forward); TwoMassTool's T_bit" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="WOB" valueReference="44" description="Weight on bit P &gt;= 0 (seed 000 P = P_c + P_fr; Spanos: F_w)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="TOB" valueReference="45" description="Torque-on-bit magnitude |M|" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="P_cut" valueReference="46" description="Cutting force P_c = z r zeta epsilon h (eq 1)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="P_fric" valueReference="47" description="Wear-flat friction force P_fr times the contact factor (eq 3)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="M_cut" valueReference="48" description="Cutting torque magnitude (eq 2; Spanos: the cutting term of eq 19)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="M_fric" valueReference="49" description="Friction torque magnitude (eq 4 times contact; Spanos: the friction term of eq 19)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="h" valueReference="50" description="Depth of cut per cutter max(0, x1(t) - x1(t - t_n)) (eq 6; 0 for the Spanos law)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="h_raw" valueReference="51" description="x1(t) - x1(t - t_n) before clamping (negative: off bottom)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x_ref" valueReference="52" description="x1(t - t_n): the rock surface ahead of the cutter (= x_bit - h_raw)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="contact" valueReference="53" description="Friction contact factor 0..1 (Spanos: 1 if F_w &gt; 0)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="delta_c" valueReference="54" description="Spanos cut depth per revolution delta_c = 2 pi r_p/Omega (eq 20)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="ROP" valueReference="55" description="Spanos rate of penetration r_p (eq 21, converted from m/h)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="x_bit" valueReference="56" description="Bit axial position used (the input x1, or the prescribed one)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_bit" valueReference="57" description="Bit axial speed used (the input v1, or the prescribed one)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="phi_bit" valueReference="58" description="Bit angle used (the input phi1, or the prescribed one)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Int32 name="friction_law" valueReference="59" description="Spanos friction curve below v_s (law 1): 0 = cubic onset s(|v|, 0, 0, v_s, mu_s), zero slope at 0 (a loaded bit creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s) through the points of eq 24, slope 1.5 mu_s/v_s at 0 (a stop: static friction up to mu_s)" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Float64 name="der(x1)" valueReference="60" description="Time derivative of x1 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="31" declaredType="m/s"/>
    <Float64 name="der(v1)" valueReference="61" description="Time derivative of v1 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="32" declaredType="m/s/s"/>
    <Float64 name="der(phi1)" valueReference="62" description="Time derivative of phi1 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="33" declaredType="rad/s"/>
    <Float64 name="der(omega)" valueReference="63" description="Time derivative of omega over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="34" declaredType="rad/s/s"/>
    <Float64 name="der(omega_top)" valueReference="64" description="Time derivative of omega_top over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="35" declaredType="rad/s/s"/>
    <Float64 name="der(F_w)" valueReference="65" description="Time derivative of F_w over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="36" declaredType="N/s"/>
    <Float64 name="der(x_delayed)" valueReference="66" description="Time derivative of x_delayed over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="37" declaredType="m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="53"/>
    <Output valueReference="54"/>
    <Output valueReference="55"/>
    <Output valueReference="56"/>
    <Output valueReference="57"/>
    <Output valueReference="58"/>
    <ContinuousStateDerivative valueReference="40"/>
    <ContinuousStateDerivative valueReference="41"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
  </ModelStructure>
</fmiModelDescription>
