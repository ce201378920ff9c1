<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TorsionChain_p50" instantiationToken="{6eafa31f-cf90-a0d3-b790-7a0490239dcc}" description="Lumped torsional drill string: top drive, p elements, BHA (seed 002, eqs 3-10)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="TorsionChain_p50" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="TorsionChain_p50" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.m/s" unit="N.m/s"/>
    <Float64Type name="W" unit="W"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-8" stepSize="0.02"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Int32 name="p" valueReference="1" description="Number of string elements p (structural: fixed in this binary, seed 002 uses p = 4)" causality="parameter" variability="fixed" start="50" min="50" max="50"/>
    <Int32 name="params" valueReference="2" description="Parameter set: 0 = the values of J_s ... c_top below (defaults: seed 002 Table 2, laboratory scale); 1 = field scale (5-in pipe, 3000 m + 8-in collars, 200 m; README), which replaces J_s ... c_top (their values are overwritten with the ones used)" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Int32 name="init_mode" valueReference="3" description="Initial state: 0 = static twist shape of initial_twist at initial_speed (phi_b = 0; overwrites the states' start values); 1 = the states' start values as set" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Float64 name="J_s" valueReference="4" description="Top-drive inertia J_s (Table 2)" causality="parameter" variability="fixed" start="0.518" declaredType="kg.m2" min="1e-9" max="1000000000.0"/>
    <Float64 name="J" valueReference="5" description="Inertia of one string element J (Table 2)" causality="parameter" variability="fixed" start="0.025" declaredType="kg.m2" min="1e-9" max="1000000000.0"/>
    <Float64 name="K_t" valueReference="6" description="Stiffness K_t of the top-drive/element and element/element links (Table 2)" causality="parameter" variability="fixed" start="0.073" declaredType="N.m/rad" min="1e-9" max="1000000000000.0"/>
    <Float64 name="C_t" valueReference="7" description="Damping C_t of the K_t links (Table 2)" causality="parameter" variability="fixed" start="0.0001" declaredType="N.m.s/rad" min="0.0" max="1000000000000.0"/>
    <Float64 name="J_b" valueReference="8" description="BHA inertia J_b (Table 2)" causality="parameter" variability="fixed" start="0.0318" declaredType="kg.m2" min="1e-9" max="1000000000.0"/>
    <Float64 name="K_b" valueReference="9" description="Stiffness K_b of the element-p/BHA link (Table 2)" causality="parameter" variability="fixed" start="0.073" declaredType="N.m/rad" min="1e-9" max="1000000000000.0"/>
    <Float64 name="C_b" valueReference="10" description="Damping C_b of the K_b link (Table 2)" causality="parameter" variability="fixed" start="0.01" declaredType="N.m.s/rad" min="0.0" max="1000000000000.0"/>
    <Float64 name="c_bha" valueReference="11" description="BHA viscous damping to ground (added, MODELS.md; eq 12 puts C_b there)" causality="parameter" variability="fixed" start="0.01" declaredType="N.m.s/rad" min="0.0" max="1000000000000.0"/>
    <Float64 name="c_top" valueReference="12" description="Top-drive viscous damping to ground (eq 12 implies C_t; 0 for eqs 3-10 literally)" causality="parameter" variability="fixed" start="0.0001" declaredType="N.m.s/rad" min="0.0" max="1000000000000.0"/>
    <Float64 name="initial_twist" valueReference="13" description="Initial twist phi_s - phi_b, spread over the links with equal link torque (phi_b = 0)" causality="parameter" variability="fixed" start="1.0" declaredType="rad" min="-1000000.0" max="1000000.0"/>
    <Float64 name="initial_speed" valueReference="14" description="Initial common speed of all bodies" causality="parameter" variability="fixed" start="0.0" declaredType="rad/s" min="-1000000.0" max="1000000.0"/>
    <Float64 name="T_drive" valueReference="15" description="Top-drive torque on J_s (eq 3)" causality="input" variability="continuous" start="0.0" declaredType="N.m"/>
    <Float64 name="T_bit" valueReference="16" description="Rock torque on the BHA (eq 5; resisting =&gt; negative for omega &gt; 0)" causality="input" variability="continuous" start="0.0" declaredType="N.m"/>
    <Float64 name="T_Y" valueReference="17" description="RSS pad friction torque on the BHA (eq 5, from RssActuator)" causality="input" variability="continuous" start="0.0" declaredType="N.m"/>
    <Float64 name="phi_s" valueReference="18" description="Top-drive angle (start used when init_mode = 1)" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="Omega" valueReference="19" description="Top-drive speed Omega (start used when init_mode = 1)" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_b" valueReference="20" description="BHA angle (start used when init_mode = 1)" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega" valueReference="21" description="BHA speed omega (start used when init_mode = 1)" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="der(phi_s)" valueReference="22" description="Derivative of phi_s" causality="local" variability="continuous" initial="calculated" derivative="18" declaredType="rad/s"/>
    <Float64 name="der(Omega)" valueReference="23" description="Top-drive angular acceleration" causality="local" variability="continuous" initial="calculated" derivative="19" declaredType="rad/s2"/>
    <Float64 name="der(phi_b)" valueReference="24" description="Derivative of phi_b" causality="local" variability="continuous" initial="calculated" derivative="20" declaredType="rad/s"/>
    <Float64 name="der(omega)" valueReference="25" description="BHA angular acceleration" causality="local" variability="continuous" initial="calculated" derivative="21" declaredType="rad/s2"/>
    <Float64 name="twist" valueReference="26" description="Total twist phi_s - phi_b" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="T_link" valueReference="27" description="Torque of the K_b/C_b link on the BHA" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="E_kin" valueReference="28" description="Kinetic energy of all bodies" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="E_pot" valueReference="29" description="Potential energy of all links" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="P_diss" valueReference="30" description="Power dissipated by the link dashpots and the ground damping" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="P_in" valueReference="31" description="Power of the external torques, T_drive Omega + (T_Y + T_bit) omega" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="phi_1" valueReference="32" description="Angle of string element 1 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_1" valueReference="33" description="Speed of string element 1 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_2" valueReference="34" description="Angle of string element 2 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_2" valueReference="35" description="Speed of string element 2 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_3" valueReference="36" description="Angle of string element 3 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_3" valueReference="37" description="Speed of string element 3 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_4" valueReference="38" description="Angle of string element 4 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_4" valueReference="39" description="Speed of string element 4 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_5" valueReference="40" description="Angle of string element 5 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_5" valueReference="41" description="Speed of string element 5 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_6" valueReference="42" description="Angle of string element 6 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_6" valueReference="43" description="Speed of string element 6 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_7" valueReference="44" description="Angle of string element 7 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_7" valueReference="45" description="Speed of string element 7 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_8" valueReference="46" description="Angle of string element 8 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_8" valueReference="47" description="Speed of string element 8 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_9" valueReference="48" description="Angle of string element 9 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_9" valueReference="49" description="Speed of string element 9 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_10" valueReference="50" description="Angle of string element 10 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_10" valueReference="51" description="Speed of string element 10 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_11" valueReference="52" description="Angle of string element 11 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_11" valueReference="53" description="Speed of string element 11 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_12" valueReference="54" description="Angle of string element 12 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_12" valueReference="55" description="Speed of string element 12 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_13" valueReference="56" description="Angle of string element 13 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_13" valueReference="57" description="Speed of string element 13 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_14" valueReference="58" description="Angle of string element 14 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_14" valueReference="59" description="Speed of string element 14 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_15" valueReference="60" description="Angle of string element 15 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_15" valueReference="61" description="Speed of string element 15 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_16" valueReference="62" description="Angle of string element 16 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_16" valueReference="63" description="Speed of string element 16 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_17" valueReference="64" description="Angle of string element 17 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_17" valueReference="65" description="Speed of string element 17 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_18" valueReference="66" description="Angle of string element 18 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_18" valueReference="67" description="Speed of string element 18 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_19" valueReference="68" description="Angle of string element 19 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_19" valueReference="69" description="Speed of string element 19 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_20" valueReference="70" description="Angle of string element 20 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_20" valueReference="71" description="Speed of string element 20 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_21" valueReference="72" description="Angle of string element 21 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_21" valueReference="73" description="Speed of string element 21 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_22" valueReference="74" description="Angle of string element 22 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_22" valueReference="75" description="Speed of string element 22 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_23" valueReference="76" description="Angle of string element 23 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_23" valueReference="77" description="Speed of string element 23 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_24" valueReference="78" description="Angle of string element 24 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_24" valueReference="79" description="Speed of string element 24 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_25" valueReference="80" description="Angle of string element 25 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_25" valueReference="81" description="Speed of string element 25 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_26" valueReference="82" description="Angle of string element 26 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_26" valueReference="83" description="Speed of string element 26 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_27" valueReference="84" description="Angle of string element 27 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_27" valueReference="85" description="Speed of string element 27 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_28" valueReference="86" description="Angle of string element 28 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_28" valueReference="87" description="Speed of string element 28 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_29" valueReference="88" description="Angle of string element 29 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_29" valueReference="89" description="Speed of string element 29 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_30" valueReference="90" description="Angle of string element 30 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_30" valueReference="91" description="Speed of string element 30 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_31" valueReference="92" description="Angle of string element 31 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_31" valueReference="93" description="Speed of string element 31 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_32" valueReference="94" description="Angle of string element 32 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_32" valueReference="95" description="Speed of string element 32 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_33" valueReference="96" description="Angle of string element 33 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_33" valueReference="97" description="Speed of string element 33 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_34" valueReference="98" description="Angle of string element 34 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_34" valueReference="99" description="Speed of string element 34 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_35" valueReference="100" description="Angle of string element 35 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_35" valueReference="101" description="Speed of string element 35 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_36" valueReference="102" description="Angle of string element 36 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_36" valueReference="103" description="Speed of string element 36 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_37" valueReference="104" description="Angle of string element 37 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_37" valueReference="105" description="Speed of string element 37 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_38" valueReference="106" description="Angle of string element 38 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_38" valueReference="107" description="Speed of string element 38 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_39" valueReference="108" description="Angle of string element 39 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_39" valueReference="109" description="Speed of string element 39 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_40" valueReference="110" description="Angle of string element 40 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_40" valueReference="111" description="Speed of string element 40 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_41" valueReference="112" description="Angle of string element 41 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_41" valueReference="113" description="Speed of string element 41 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_42" valueReference="114" description="Angle of string element 42 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_42" valueReference="115" description="Speed of string element 42 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_43" valueReference="116" description="Angle of string element 43 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_43" valueReference="117" description="Speed of string element 43 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_44" valueReference="118" description="Angle of string element 44 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_44" valueReference="119" description="Speed of string element 44 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_45" valueReference="120" description="Angle of string element 45 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_45" valueReference="121" description="Speed of string element 45 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_46" valueReference="122" description="Angle of string element 46 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_46" valueReference="123" description="Speed of string element 46 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_47" valueReference="124" description="Angle of string element 47 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_47" valueReference="125" description="Speed of string element 47 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_48" valueReference="126" description="Angle of string element 48 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_48" valueReference="127" description="Speed of string element 48 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_49" valueReference="128" description="Angle of string element 49 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_49" valueReference="129" description="Speed of string element 49 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi_50" valueReference="130" description="Angle of string element 50 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="omega_50" valueReference="131" description="Speed of string element 50 (start used when init_mode = 1)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="der(phi_1)" valueReference="132" description="Derivative of phi_1" causality="local" variability="continuous" initial="calculated" derivative="32" declaredType="rad/s"/>
    <Float64 name="der(omega_1)" valueReference="133" description="Angular acceleration of string element 1" causality="local" variability="continuous" initial="calculated" derivative="33" declaredType="rad/s2"/>
    <Float64 name="der(phi_2)" valueReference="134" description="Derivative of phi_2" causality="local" variability="continuous" initial="calculated" derivative="34" declaredType="rad/s"/>
    <Float64 name="der(omega_2)" valueReference="135" description="Angular acceleration of string element 2" causality="local" variability="continuous" initial="calculated" derivative="35" declaredType="rad/s2"/>
    <Float64 name="der(phi_3)" valueReference="136" description="Derivative of phi_3" causality="local" variability="continuous" initial="calculated" derivative="36" declaredType="rad/s"/>
    <Float64 name="der(omega_3)" valueReference="137" description="Angular acceleration of string element 3" causality="local" variability="continuous" initial="calculated" derivative="37" declaredType="rad/s2"/>
    <Float64 name="der(phi_4)" valueReference="138" description="Derivative of phi_4" causality="local" variability="continuous" initial="calculated" derivative="38" declaredType="rad/s"/>
    <Float64 name="der(omega_4)" valueReference="139" description="Angular acceleration of string element 4" causality="local" variability="continuous" initial="calculated" derivative="39" declaredType="rad/s2"/>
    <Float64 name="der(phi_5)" valueReference="140" description="Derivative of phi_5" causality="local" variability="continuous" initial="calculated" derivative="40" declaredType="rad/s"/>
    <Float64 name="der(omega_5)" valueReference="141" description="Angular acceleration of string element 5" causality="local" variability="continuous" initial="calculated" derivative="41" declaredType="rad/s2"/>
    <Float64 name="der(phi_6)" valueReference="142" description="Derivative of phi_6" causality="local" variability="continuous" initial="calculated" derivative="42" declaredType="rad/s"/>
    <Float64 name="der(omega_6)" valueReference="143" description="Angular acceleration of string element 6" causality="local" variability="continuous" initial="calculated" derivative="43" declaredType="rad/s2"/>
    <Float64 name="der(phi_7)" valueReference="144" description="Derivative of phi_7" causality="local" variability="continuous" initial="calculated" derivative="44" declaredType="rad/s"/>
    <Float64 name="der(omega_7)" valueReference="145" description="Angular acceleration of string element 7" causality="local" variability="continuous" initial="calculated" derivative="45" declaredType="rad/s2"/>
    <Float64 name="der(phi_8)" valueReference="146" description="Derivative of phi_8" causality="local" variability="continuous" initial="calculated" derivative="46" declaredType="rad/s"/>
    <Float64 name="der(omega_8)" valueReference="147" description="Angular acceleration of string element 8" causality="local" variability="continuous" initial="calculated" derivative="47" declaredType="rad/s2"/>
    <Float64 name="der(phi_9)" valueReference="148" description="Derivative of phi_9" causality="local" variability="continuous" initial="calculated" derivative="48" declaredType="rad/s"/>
    <Float64 name="der(omega_9)" valueReference="149" description="Angular acceleration of string element 9" causality="local" variability="continuous" initial="calculated" derivative="49" declaredType="rad/s2"/>
    <Float64 name="der(phi_10)" valueReference="150" description="Derivative of phi_10" causality="local" variability="continuous" initial="calculated" derivative="50" declaredType="rad/s"/>
    <Float64 name="der(omega_10)" valueReference="151" description="Angular acceleration of string element 10" causality="local" variability="continuous" initial="calculated" derivative="51" declaredType="rad/s2"/>
    <Float64 name="der(phi_11)" valueReference="152" description="Derivative of phi_11" causality="local" variability="continuous" initial="calculated" derivative="52" declaredType="rad/s"/>
    <Float64 name="der(omega_11)" valueReference="153" description="Angular acceleration of string element 11" causality="local" variability="continuous" initial="calculated" derivative="53" declaredType="rad/s2"/>
    <Float64 name="der(phi_12)" valueReference="154" description="Derivative of phi_12" causality="local" variability="continuous" initial="calculated" derivative="54" declaredType="rad/s"/>
    <Float64 name="der(omega_12)" valueReference="155" description="Angular acceleration of string element 12" causality="local" variability="continuous" initial="calculated" derivative="55" declaredType="rad/s2"/>
    <Float64 name="der(phi_13)" valueReference="156" description="Derivative of phi_13" causality="local" variability="continuous" initial="calculated" derivative="56" declaredType="rad/s"/>
    <Float64 name="der(omega_13)" valueReference="157" description="Angular acceleration of string element 13" causality="local" variability="continuous" initial="calculated" derivative="57" declaredType="rad/s2"/>
    <Float64 name="der(phi_14)" valueReference="158" description="Derivative of phi_14" causality="local" variability="continuous" initial="calculated" derivative="58" declaredType="rad/s"/>
    <Float64 name="der(omega_14)" valueReference="159" description="Angular acceleration of string element 14" causality="local" variability="continuous" initial="calculated" derivative="59" declaredType="rad/s2"/>
    <Float64 name="der(phi_15)" valueReference="160" description="Derivative of phi_15" causality="local" variability="continuous" initial="calculated" derivative="60" declaredType="rad/s"/>
    <Float64 name="der(omega_15)" valueReference="161" description="Angular acceleration of string element 15" causality="local" variability="continuous" initial="calculated" derivative="61" declaredType="rad/s2"/>
    <Float64 name="der(phi_16)" valueReference="162" description="Derivative of phi_16" causality="local" variability="continuous" initial="calculated" derivative="62" declaredType="rad/s"/>
    <Float64 name="der(omega_16)" valueReference="163" description="Angular acceleration of string element 16" causality="local" variability="continuous" initial="calculated" derivative="63" declaredType="rad/s2"/>
    <Float64 name="der(phi_17)" valueReference="164" description="Derivative of phi_17" causality="local" variability="continuous" initial="calculated" derivative="64" declaredType="rad/s"/>
    <Float64 name="der(omega_17)" valueReference="165" description="Angular acceleration of string element 17" causality="local" variability="continuous" initial="calculated" derivative="65" declaredType="rad/s2"/>
    <Float64 name="der(phi_18)" valueReference="166" description="Derivative of phi_18" causality="local" variability="continuous" initial="calculated" derivative="66" declaredType="rad/s"/>
    <Float64 name="der(omega_18)" valueReference="167" description="Angular acceleration of string element 18" causality="local" variability="continuous" initial="calculated" derivative="67" declaredType="rad/s2"/>
    <Float64 name="der(phi_19)" valueReference="168" description="Derivative of phi_19" causality="local" variability="continuous" initial="calculated" derivative="68" declaredType="rad/s"/>
    <Float64 name="der(omega_19)" valueReference="169" description="Angular acceleration of string element 19" causality="local" variability="continuous" initial="calculated" derivative="69" declaredType="rad/s2"/>
    <Float64 name="der(phi_20)" valueReference="170" description="Derivative of phi_20" causality="local" variability="continuous" initial="calculated" derivative="70" declaredType="rad/s"/>
    <Float64 name="der(omega_20)" valueReference="171" description="Angular acceleration of string element 20" causality="local" variability="continuous" initial="calculated" derivative="71" declaredType="rad/s2"/>
    <Float64 name="der(phi_21)" valueReference="172" description="Derivative of phi_21" causality="local" variability="continuous" initial="calculated" derivative="72" declaredType="rad/s"/>
    <Float64 name="der(omega_21)" valueReference="173" description="Angular acceleration of string element 21" causality="local" variability="continuous" initial="calculated" derivative="73" declaredType="rad/s2"/>
    <Float64 name="der(phi_22)" valueReference="174" description="Derivative of phi_22" causality="local" variability="continuous" initial="calculated" derivative="74" declaredType="rad/s"/>
    <Float64 name="der(omega_22)" valueReference="175" description="Angular acceleration of string element 22" causality="local" variability="continuous" initial="calculated" derivative="75" declaredType="rad/s2"/>
    <Float64 name="der(phi_23)" valueReference="176" description="Derivative of phi_23" causality="local" variability="continuous" initial="calculated" derivative="76" declaredType="rad/s"/>
    <Float64 name="der(omega_23)" valueReference="177" description="Angular acceleration of string element 23" causality="local" variability="continuous" initial="calculated" derivative="77" declaredType="rad/s2"/>
    <Float64 name="der(phi_24)" valueReference="178" description="Derivative of phi_24" causality="local" variability="continuous" initial="calculated" derivative="78" declaredType="rad/s"/>
    <Float64 name="der(omega_24)" valueReference="179" description="Angular acceleration of string element 24" causality="local" variability="continuous" initial="calculated" derivative="79" declaredType="rad/s2"/>
    <Float64 name="der(phi_25)" valueReference="180" description="Derivative of phi_25" causality="local" variability="continuous" initial="calculated" derivative="80" declaredType="rad/s"/>
    <Float64 name="der(omega_25)" valueReference="181" description="Angular acceleration of string element 25" causality="local" variability="continuous" initial="calculated" derivative="81" declaredType="rad/s2"/>
    <Float64 name="der(phi_26)" valueReference="182" description="Derivative of phi_26" causality="local" variability="continuous" initial="calculated" derivative="82" declaredType="rad/s"/>
    <Float64 name="der(omega_26)" valueReference="183" description="Angular acceleration of string element 26" causality="local" variability="continuous" initial="calculated" derivative="83" declaredType="rad/s2"/>
    <Float64 name="der(phi_27)" valueReference="184" description="Derivative of phi_27" causality="local" variability="continuous" initial="calculated" derivative="84" declaredType="rad/s"/>
    <Float64 name="der(omega_27)" valueReference="185" description="Angular acceleration of string element 27" causality="local" variability="continuous" initial="calculated" derivative="85" declaredType="rad/s2"/>
    <Float64 name="der(phi_28)" valueReference="186" description="Derivative of phi_28" causality="local" variability="continuous" initial="calculated" derivative="86" declaredType="rad/s"/>
    <Float64 name="der(omega_28)" valueReference="187" description="Angular acceleration of string element 28" causality="local" variability="continuous" initial="calculated" derivative="87" declaredType="rad/s2"/>
    <Float64 name="der(phi_29)" valueReference="188" description="Derivative of phi_29" causality="local" variability="continuous" initial="calculated" derivative="88" declaredType="rad/s"/>
    <Float64 name="der(omega_29)" valueReference="189" description="Angular acceleration of string element 29" causality="local" variability="continuous" initial="calculated" derivative="89" declaredType="rad/s2"/>
    <Float64 name="der(phi_30)" valueReference="190" description="Derivative of phi_30" causality="local" variability="continuous" initial="calculated" derivative="90" declaredType="rad/s"/>
    <Float64 name="der(omega_30)" valueReference="191" description="Angular acceleration of string element 30" causality="local" variability="continuous" initial="calculated" derivative="91" declaredType="rad/s2"/>
    <Float64 name="der(phi_31)" valueReference="192" description="Derivative of phi_31" causality="local" variability="continuous" initial="calculated" derivative="92" declaredType="rad/s"/>
    <Float64 name="der(omega_31)" valueReference="193" description="Angular acceleration of string element 31" causality="local" variability="continuous" initial="calculated" derivative="93" declaredType="rad/s2"/>
    <Float64 name="der(phi_32)" valueReference="194" description="Derivative of phi_32" causality="local" variability="continuous" initial="calculated" derivative="94" declaredType="rad/s"/>
    <Float64 name="der(omega_32)" valueReference="195" description="Angular acceleration of string element 32" causality="local" variability="continuous" initial="calculated" derivative="95" declaredType="rad/s2"/>
    <Float64 name="der(phi_33)" valueReference="196" description="Derivative of phi_33" causality="local" variability="continuous" initial="calculated" derivative="96" declaredType="rad/s"/>
    <Float64 name="der(omega_33)" valueReference="197" description="Angular acceleration of string element 33" causality="local" variability="continuous" initial="calculated" derivative="97" declaredType="rad/s2"/>
    <Float64 name="der(phi_34)" valueReference="198" description="Derivative of phi_34" causality="local" variability="continuous" initial="calculated" derivative="98" declaredType="rad/s"/>
    <Float64 name="der(omega_34)" valueReference="199" description="Angular acceleration of string element 34" causality="local" variability="continuous" initial="calculated" derivative="99" declaredType="rad/s2"/>
    <Float64 name="der(phi_35)" valueReference="200" description="Derivative of phi_35" causality="local" variability="continuous" initial="calculated" derivative="100" declaredType="rad/s"/>
    <Float64 name="der(omega_35)" valueReference="201" description="Angular acceleration of string element 35" causality="local" variability="continuous" initial="calculated" derivative="101" declaredType="rad/s2"/>
    <Float64 name="der(phi_36)" valueReference="202" description="Derivative of phi_36" causality="local" variability="continuous" initial="calculated" derivative="102" declaredType="rad/s"/>
    <Float64 name="der(omega_36)" valueReference="203" description="Angular acceleration of string element 36" causality="local" variability="continuous" initial="calculated" derivative="103" declaredType="rad/s2"/>
    <Float64 name="der(phi_37)" valueReference="204" description="Derivative of phi_37" causality="local" variability="continuous" initial="calculated" derivative="104" declaredType="rad/s"/>
    <Float64 name="der(omega_37)" valueReference="205" description="Angular acceleration of string element 37" causality="local" variability="continuous" initial="calculated" derivative="105" declaredType="rad/s2"/>
    <Float64 name="der(phi_38)" valueReference="206" description="Derivative of phi_38" causality="local" variability="continuous" initial="calculated" derivative="106" declaredType="rad/s"/>
    <Float64 name="der(omega_38)" valueReference="207" description="Angular acceleration of string element 38" causality="local" variability="continuous" initial="calculated" derivative="107" declaredType="rad/s2"/>
    <Float64 name="der(phi_39)" valueReference="208" description="Derivative of phi_39" causality="local" variability="continuous" initial="calculated" derivative="108" declaredType="rad/s"/>
    <Float64 name="der(omega_39)" valueReference="209" description="Angular acceleration of string element 39" causality="local" variability="continuous" initial="calculated" derivative="109" declaredType="rad/s2"/>
    <Float64 name="der(phi_40)" valueReference="210" description="Derivative of phi_40" causality="local" variability="continuous" initial="calculated" derivative="110" declaredType="rad/s"/>
    <Float64 name="der(omega_40)" valueReference="211" description="Angular acceleration of string element 40" causality="local" variability="continuous" initial="calculated" derivative="111" declaredType="rad/s2"/>
    <Float64 name="der(phi_41)" valueReference="212" description="Derivative of phi_41" causality="local" variability="continuous" initial="calculated" derivative="112" declaredType="rad/s"/>
    <Float64 name="der(omega_41)" valueReference="213" description="Angular acceleration of string element 41" causality="local" variability="continuous" initial="calculated" derivative="113" declaredType="rad/s2"/>
    <Float64 name="der(phi_42)" valueReference="214" description="Derivative of phi_42" causality="local" variability="continuous" initial="calculated" derivative="114" declaredType="rad/s"/>
    <Float64 name="der(omega_42)" valueReference="215" description="Angular acceleration of string element 42" causality="local" variability="continuous" initial="calculated" derivative="115" declaredType="rad/s2"/>
    <Float64 name="der(phi_43)" valueReference="216" description="Derivative of phi_43" causality="local" variability="continuous" initial="calculated" derivative="116" declaredType="rad/s"/>
    <Float64 name="der(omega_43)" valueReference="217" description="Angular acceleration of string element 43" causality="local" variability="continuous" initial="calculated" derivative="117" declaredType="rad/s2"/>
    <Float64 name="der(phi_44)" valueReference="218" description="Derivative of phi_44" causality="local" variability="continuous" initial="calculated" derivative="118" declaredType="rad/s"/>
    <Float64 name="der(omega_44)" valueReference="219" description="Angular acceleration of string element 44" causality="local" variability="continuous" initial="calculated" derivative="119" declaredType="rad/s2"/>
    <Float64 name="der(phi_45)" valueReference="220" description="Derivative of phi_45" causality="local" variability="continuous" initial="calculated" derivative="120" declaredType="rad/s"/>
    <Float64 name="der(omega_45)" valueReference="221" description="Angular acceleration of string element 45" causality="local" variability="continuous" initial="calculated" derivative="121" declaredType="rad/s2"/>
    <Float64 name="der(phi_46)" valueReference="222" description="Derivative of phi_46" causality="local" variability="continuous" initial="calculated" derivative="122" declaredType="rad/s"/>
    <Float64 name="der(omega_46)" valueReference="223" description="Angular acceleration of string element 46" causality="local" variability="continuous" initial="calculated" derivative="123" declaredType="rad/s2"/>
    <Float64 name="der(phi_47)" valueReference="224" description="Derivative of phi_47" causality="local" variability="continuous" initial="calculated" derivative="124" declaredType="rad/s"/>
    <Float64 name="der(omega_47)" valueReference="225" description="Angular acceleration of string element 47" causality="local" variability="continuous" initial="calculated" derivative="125" declaredType="rad/s2"/>
    <Float64 name="der(phi_48)" valueReference="226" description="Derivative of phi_48" causality="local" variability="continuous" initial="calculated" derivative="126" declaredType="rad/s"/>
    <Float64 name="der(omega_48)" valueReference="227" description="Angular acceleration of string element 48" causality="local" variability="continuous" initial="calculated" derivative="127" declaredType="rad/s2"/>
    <Float64 name="der(phi_49)" valueReference="228" description="Derivative of phi_49" causality="local" variability="continuous" initial="calculated" derivative="128" declaredType="rad/s"/>
    <Float64 name="der(omega_49)" valueReference="229" description="Angular acceleration of string element 49" causality="local" variability="continuous" initial="calculated" derivative="129" declaredType="rad/s2"/>
    <Float64 name="der(phi_50)" valueReference="230" description="Derivative of phi_50" causality="local" variability="continuous" initial="calculated" derivative="130" declaredType="rad/s"/>
    <Float64 name="der(omega_50)" valueReference="231" description="Angular acceleration of string element 50" causality="local" variability="continuous" initial="calculated" derivative="131" declaredType="rad/s2"/>
    <Float64 name="der(T_drive)" valueReference="232" description="Time derivative of T_drive over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="15" declaredType="N.m/s"/>
    <Float64 name="der(T_bit)" valueReference="233" description="Time derivative of T_bit over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="16" declaredType="N.m/s"/>
    <Float64 name="der(T_Y)" valueReference="234" description="Time derivative of T_Y over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="17" declaredType="N.m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <ContinuousStateDerivative valueReference="22"/>
    <ContinuousStateDerivative valueReference="23"/>
    <ContinuousStateDerivative valueReference="24"/>
    <ContinuousStateDerivative valueReference="25"/>
    <ContinuousStateDerivative valueReference="132"/>
    <ContinuousStateDerivative valueReference="133"/>
    <ContinuousStateDerivative valueReference="134"/>
    <ContinuousStateDerivative valueReference="135"/>
    <ContinuousStateDerivative valueReference="136"/>
    <ContinuousStateDerivative valueReference="137"/>
    <ContinuousStateDerivative valueReference="138"/>
    <ContinuousStateDerivative valueReference="139"/>
    <ContinuousStateDerivative valueReference="140"/>
    <ContinuousStateDerivative valueReference="141"/>
    <ContinuousStateDerivative valueReference="142"/>
    <ContinuousStateDerivative valueReference="143"/>
    <ContinuousStateDerivative valueReference="144"/>
    <ContinuousStateDerivative valueReference="145"/>
    <ContinuousStateDerivative valueReference="146"/>
    <ContinuousStateDerivative valueReference="147"/>
    <ContinuousStateDerivative valueReference="148"/>
    <ContinuousStateDerivative valueReference="149"/>
    <ContinuousStateDerivative valueReference="150"/>
    <ContinuousStateDerivative valueReference="151"/>
    <ContinuousStateDerivative valueReference="152"/>
    <ContinuousStateDerivative valueReference="153"/>
    <ContinuousStateDerivative valueReference="154"/>
    <ContinuousStateDerivative valueReference="155"/>
    <ContinuousStateDerivative valueReference="156"/>
    <ContinuousStateDerivative valueReference="157"/>
    <ContinuousStateDerivative valueReference="158"/>
    <ContinuousStateDerivative valueReference="159"/>
    <ContinuousStateDerivative valueReference="160"/>
    <ContinuousStateDerivative valueReference="161"/>
    <ContinuousStateDerivative valueReference="162"/>
    <ContinuousStateDerivative valueReference="163"/>
    <ContinuousStateDerivative valueReference="164"/>
    <ContinuousStateDerivative valueReference="165"/>
    <ContinuousStateDerivative valueReference="166"/>
    <ContinuousStateDerivative valueReference="167"/>
    <ContinuousStateDerivative valueReference="168"/>
    <ContinuousStateDerivative valueReference="169"/>
    <ContinuousStateDerivative valueReference="170"/>
    <ContinuousStateDerivative valueReference="171"/>
    <ContinuousStateDerivative valueReference="172"/>
    <ContinuousStateDerivative valueReference="173"/>
    <ContinuousStateDerivative valueReference="174"/>
    <ContinuousStateDerivative valueReference="175"/>
    <ContinuousStateDerivative valueReference="176"/>
    <ContinuousStateDerivative valueReference="177"/>
    <ContinuousStateDerivative valueReference="178"/>
    <ContinuousStateDerivative valueReference="179"/>
    <ContinuousStateDerivative valueReference="180"/>
    <ContinuousStateDerivative valueReference="181"/>
    <ContinuousStateDerivative valueReference="182"/>
    <ContinuousStateDerivative valueReference="183"/>
    <ContinuousStateDerivative valueReference="184"/>
    <ContinuousStateDerivative valueReference="185"/>
    <ContinuousStateDerivative valueReference="186"/>
    <ContinuousStateDerivative valueReference="187"/>
    <ContinuousStateDerivative valueReference="188"/>
    <ContinuousStateDerivative valueReference="189"/>
    <ContinuousStateDerivative valueReference="190"/>
    <ContinuousStateDerivative valueReference="191"/>
    <ContinuousStateDerivative valueReference="192"/>
    <ContinuousStateDerivative valueReference="193"/>
    <ContinuousStateDerivative valueReference="194"/>
    <ContinuousStateDerivative valueReference="195"/>
    <ContinuousStateDerivative valueReference="196"/>
    <ContinuousStateDerivative valueReference="197"/>
    <ContinuousStateDerivative valueReference="198"/>
    <ContinuousStateDerivative valueReference="199"/>
    <ContinuousStateDerivative valueReference="200"/>
    <ContinuousStateDerivative valueReference="201"/>
    <ContinuousStateDerivative valueReference="202"/>
    <ContinuousStateDerivative valueReference="203"/>
    <ContinuousStateDerivative valueReference="204"/>
    <ContinuousStateDerivative valueReference="205"/>
    <ContinuousStateDerivative valueReference="206"/>
    <ContinuousStateDerivative valueReference="207"/>
    <ContinuousStateDerivative valueReference="208"/>
    <ContinuousStateDerivative valueReference="209"/>
    <ContinuousStateDerivative valueReference="210"/>
    <ContinuousStateDerivative valueReference="211"/>
    <ContinuousStateDerivative valueReference="212"/>
    <ContinuousStateDerivative valueReference="213"/>
    <ContinuousStateDerivative valueReference="214"/>
    <ContinuousStateDerivative valueReference="215"/>
    <ContinuousStateDerivative valueReference="216"/>
    <ContinuousStateDerivative valueReference="217"/>
    <ContinuousStateDerivative valueReference="218"/>
    <ContinuousStateDerivative valueReference="219"/>
    <ContinuousStateDerivative valueReference="220"/>
    <ContinuousStateDerivative valueReference="221"/>
    <ContinuousStateDerivative valueReference="222"/>
    <ContinuousStateDerivative valueReference="223"/>
    <ContinuousStateDerivative valueReference="224"/>
    <ContinuousStateDerivative valueReference="225"/>
    <ContinuousStateDerivative valueReference="226"/>
    <ContinuousStateDerivative valueReference="227"/>
    <ContinuousStateDerivative valueReference="228"/>
    <ContinuousStateDerivative valueReference="229"/>
    <ContinuousStateDerivative valueReference="230"/>
    <ContinuousStateDerivative valueReference="231"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
  </ModelStructure>
</fmiModelDescription>
