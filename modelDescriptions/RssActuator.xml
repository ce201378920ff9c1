<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RssActuator" guid="{d232e63f-3bdf-9848-8739-c04f11f18ad1}" description="Push-the-bit RSS: hydraulic master/slave actuator and pad friction torque (seed 002, eqs 13-18)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RssActuator" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RssActuator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-8" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent"><Real unit="s"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="M_a" valueReference="1" description="Master inertia M_a (Table 2 M_1)" causality="parameter" variability="fixed"><Real start="1000.0" unit="kg" min="1e-6" max="1000000000.0"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="M_p" valueReference="2" description="Slave (pad) inertia M_p (Table 2 M_2)" causality="parameter" variability="fixed"><Real start="12.5" unit="kg" min="1e-6" max="1000000000.0"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="A_p" valueReference="3" description="Piston area A_p, F_a = A_p dp (= eq 18 slope, 5.4275 kN/MPa)" causality="parameter" variability="fixed"><Real start="0.0054275" unit="m2" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="c_v" valueReference="4" description="Master viscous loss c_v (not in the paper; master mode 23 % critical)" causality="parameter" variability="fixed"><Real start="100000.0" unit="N.s/m" min="0.0" max="1000000000000.0"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="K_s" valueReference="5" description="Equivalent fluid stiffness K_s (Table 2's 1.2e-4 is not hydraulic; README); f_F = 453 Hz" causality="parameter" variability="fixed"><Real start="100000000.0" unit="N/m" min="1e-12" max="100000000000000.0"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="k_w" valueReference="6" description="Pad-wall contact stiffness (added: keeps X_p bounded; 0 = free two-mass oscillator)" causality="parameter" variability="fixed"><Real start="100000000.0" unit="N/m" min="0.0" max="100000000000000.0"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="c_w" valueReference="7" description="Pad-wall contact damping (added; pad mode 10 % critical)" causality="parameter" variability="fixed"><Real start="10000.0" unit="N.s/m" min="0.0" max="1000000000000.0"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="steering_gain" valueReference="8" description="Eq 18 slope, N/Pa = m2 (5.4275 kN/MPa)" causality="parameter" variability="fixed"><Real start="0.0054275" unit="m2" min="0.0" max="1000.0"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="steering_offset" valueReference="9" description="Eq 18 intercept (0.1057 kN)" causality="parameter" variability="fixed"><Real start="105.7" unit="N" min="-1000000000.0" max="1000000000.0"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="R" valueReference="10" description="Pad radius, lever arm of the pad friction (text of eq 13)" causality="parameter" variability="fixed"><Real start="0.0841" unit="m" min="1e-6" max="10.0"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="n_pads" valueReference="11" description="Number of pads (Fig. 4c: 3); phase = n_pads phi_b in rotation mode" causality="parameter" variability="fixed"><Integer start="3" min="1" max="12"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="phase_mode" valueReference="12" description="Pad phase in N = F_steering max(0, sin(phase)): 0 = rotation, n_pads phi_b (default, MODELS.md); 1 = eq 13 literal, t/(2 pi f_F) with eq 17 as printed; 2 = eq 13 consistent, 2 pi f_F t with the two-mass f_F; 3 = eq 13 forcing at a parameter, Omega_F t" causality="parameter" variability="fixed"><Integer start="0" min="0" max="3"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="kinematics" valueReference="13" description="BHA angle for the pad phase: 0 = integrate the input omega internally (standalone; phi_b is ignored), 1 = take the input phi_b (coupled to TorsionChain)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="mu_s" valueReference="14" description="Static pad friction coefficient (Table 2)" causality="parameter" variability="fixed"><Real start="0.35" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="mu_d" valueReference="15" description="Dynamic pad friction coefficient (Table 2)" causality="parameter" variability="fixed"><Real start="0.3" min="0.0" max="10.0"/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="v_s" valueReference="16" description="Stiction transition speed of the friction curve (not given; about 1 rpm)" causality="parameter" variability="fixed"><Real start="0.1" unit="rad/s" min="1e-9" max="1000000.0"/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="v_d" valueReference="17" description="Dynamic transition speed of the friction curve (&gt; v_s; not given; about 10 rpm)" causality="parameter" variability="fixed"><Real start="1.0" unit="rad/s" min="1e-9" max="1000000.0"/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="dp" valueReference="18" description="Pressure drop across the actuator (eq 18 uses MPa; converted)" causality="input" variability="continuous"><Real start="5000000.0" unit="Pa"/></ScalarVariable>
    <!-- index 20 --><ScalarVariable name="omega" valueReference="19" description="BHA speed (default 60 rpm so the pads cycle standalone)" causality="input" variability="continuous"><Real start="6.283185307179586" unit="rad/s"/></ScalarVariable>
    <!-- index 21 --><ScalarVariable name="phi_b" valueReference="20" description="BHA angle (used when kinematics = 1)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 22 --><ScalarVariable name="X_a" valueReference="21" description="Master displacement" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 23 --><ScalarVariable name="V_a" valueReference="22" description="Master velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <!-- index 24 --><ScalarVariable name="X_p" valueReference="23" description="Pad (slave) shift" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 25 --><ScalarVariable name="V_p" valueReference="24" description="Pad (slave) velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <!-- index 26 --><ScalarVariable name="phi_int" valueReference="25" description="BHA angle integrated from omega (kinematics = 0)" causality="local" variability="continuous" initial="exact"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 27 --><ScalarVariable name="der(X_a)" valueReference="26" description="Derivative of X_a" causality="local" variability="continuous" initial="calculated"><Real derivative="22" unit="m/s"/></ScalarVariable>
    <!-- index 28 --><ScalarVariable name="der(V_a)" valueReference="27" description="Master acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="23" unit="m/s2"/></ScalarVariable>
    <!-- index 29 --><ScalarVariable name="der(X_p)" valueReference="28" description="Derivative of X_p" causality="local" variability="continuous" initial="calculated"><Real derivative="24" unit="m/s"/></ScalarVariable>
    <!-- index 30 --><ScalarVariable name="der(V_p)" valueReference="29" description="Pad acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="25" unit="m/s2"/></ScalarVariable>
    <!-- index 31 --><ScalarVariable name="der(phi_int)" valueReference="30" description="Derivative of phi_int" causality="local" variability="continuous" initial="calculated"><Real derivative="26" unit="rad/s"/></ScalarVariable>
    <!-- index 32 --><ScalarVariable name="T_Y" valueReference="31" description="Pad friction torque on the BHA, -N m(|omega|) R sgn(omega) (eq 13)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 33 --><ScalarVariable name="F_steering" valueReference="32" description="Steering force of eq 18 (clamped &gt;= 0)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 34 --><ScalarVariable name="N" valueReference="33" description="Normal force of the active pad, F_steering max(0, sin(phase))" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 35 --><ScalarVariable name="phase" valueReference="34" description="Pad phase" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 36 --><ScalarVariable name="F_w" valueReference="35" description="Pad-wall contact force k_w X_p + c_w V_p" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 37 --><ScalarVariable name="f_F" valueReference="36" description="Two-mass frequency of eq 17 (consistent form)" causality="output" variability="continuous" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- index 38 --><ScalarVariable name="Omega_F" valueReference="37" description="Pad forcing frequency Omega_F of phase_mode 3 (eq 13 time forcing; default 1 Hz)" causality="parameter" variability="fixed"><Real start="6.283185307179586" unit="rad/s" min="1e-6" max="100000.0"/></ScalarVariable>
    <!-- index 39 --><ScalarVariable name="pad_drive" valueReference="38" description="Pad normal force: 0 = static, F_steering max(0, sin(phase)) from eq 18 (the actuator runs beside it with F_a = A_p dp); 1 = actuator, the valve gives F_a = F_steering(dp) max(0, sin(phase)) on the master and N = max(0, k_w X_p + c_w V_p), the pad-wall force out of the actuator's states" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 40 --><ScalarVariable name="friction_law" valueReference="39" description="Pad friction curve below v_s: 0 = cubic onset (zero slope at 0, a loaded BHA creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s), slope 1.5 mu_s/v_s at 0 (a stop), as BitRock's friction_law" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 41 --><ScalarVariable name="F_a" valueReference="40" description="Hydraulic force on the master (A_p dp, or the valve-modulated eq-18 force)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 42 --><ScalarVariable name="E_act" valueReference="41" description="Actuator energy: kinetic + fluid spring + wall spring" causality="output" variability="continuous" initial="calculated"><Real unit="J"/></ScalarVariable>
    <!-- index 43 --><ScalarVariable name="P_hyd" valueReference="42" description="Hydraulic input power F_a V_a" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 44 --><ScalarVariable name="P_loss" valueReference="43" description="Actuator dissipation c_v V_a^2 + c_w V_p^2 (dE_act/dt = P_hyd - P_loss)" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </Outputs>
    <Derivatives>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
