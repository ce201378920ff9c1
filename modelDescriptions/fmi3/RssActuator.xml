<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RssActuator" instantiationToken="{377a39b1-6fa6-3e82-26b9-45310bf28586}" description="Push-the-bit RSS: hydraulic master/slave actuator and pad friction torque (seed 002, eqs 13-18)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="RssActuator" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="RssActuator" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="Pa/s"><BaseUnit kg="1" m="-1" s="-3"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s/s"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="Pa" unit="Pa"/>
    <Float64Type name="Pa/s" unit="Pa/s"/>
    <Float64Type name="W" unit="W"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m2" unit="m2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-8" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="M_a" valueReference="1" description="Master inertia M_a (Table 2 M_1)" causality="parameter" variability="fixed" start="1000.0" declaredType="kg" min="1e-6" max="1000000000.0"/>
    <Float64 name="M_p" valueReference="2" description="Slave (pad) inertia M_p (Table 2 M_2)" causality="parameter" variability="fixed" start="12.5" declaredType="kg" min="1e-6" max="1000000000.0"/>
    <Float64 name="A_p" valueReference="3" description="Piston area A_p, F_a = A_p dp (= eq 18 slope, 5.4275 kN/MPa)" causality="parameter" variability="fixed" start="0.0054275" declaredType="m2" min="0.0" max="10.0"/>
    <Float64 name="c_v" valueReference="4" description="Master viscous loss c_v (not in the paper; master mode 23 % critical)" causality="parameter" variability="fixed" start="100000.0" declaredType="N.s/m" min="0.0" max="1000000000000.0"/>
    <Float64 name="K_s" valueReference="5" description="Equivalent fluid stiffness K_s (Table 2's 1.2e-4 is not hydraulic; README); f_F = 453 Hz" causality="parameter" variability="fixed" start="100000000.0" declaredType="N/m" min="1e-12" max="100000000000000.0"/>
    <Float64 name="k_w" valueReference="6" description="Pad-wall contact stiffness (added: keeps X_p bounded; 0 = free two-mass oscillator)" causality="parameter" variability="fixed" start="100000000.0" declaredType="N/m" min="0.0" max="100000000000000.0"/>
    <Float64 name="c_w" valueReference="7" description="Pad-wall contact damping (added; pad mode 10 % critical)" causality="parameter" variability="fixed" start="10000.0" declaredType="N.s/m" min="0.0" max="1000000000000.0"/>
    <Float64 name="steering_gain" valueReference="8" description="Eq 18 slope, N/Pa = m2 (5.4275 kN/MPa)" causality="parameter" variability="fixed" start="0.0054275" declaredType="m2" min="0.0" max="1000.0"/>
    <Float64 name="steering_offset" valueReference="9" description="Eq 18 intercept (0.1057 kN)" causality="parameter" variability="fixed" start="105.7" declaredType="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="R" valueReference="10" description="Pad radius, lever arm of the pad friction (text of eq 13)" causality="parameter" variability="fixed" start="0.0841" declaredType="m" min="1e-6" max="10.0"/>
    <Int32 name="n_pads" valueReference="11" description="Number of pads (Fig. 4c: 3); phase = n_pads phi_b in rotation mode" causality="parameter" variability="fixed" start="3" min="1" max="12"/>
    <Int32 name="phase_mode" valueReference="12" description="Pad phase in N = F_steering max(0, sin(phase)): 0 = rotation, n_pads phi_b (default, MODELS.md); 1 = eq 13 literal, t/(2 pi f_F) with eq 17 as printed; 2 = eq 13 consistent, 2 pi f_F t with the two-mass f_F; 3 = eq 13 forcing at a parameter, Omega_F t" causality="parameter" variability="fixed" start="0" min="0" max="3"/>
    <Int32 name="kinematics" valueReference="13" description="BHA angle for the pad phase: 0 = integrate the input omega internally (standalone; phi_b is ignored), 1 = take the input phi_b (coupled to TorsionChain)" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Float64 name="mu_s" valueReference="14" description="Static pad friction coefficient (Table 2)" causality="parameter" variability="fixed" start="0.35" min="0.0" max="10.0"/>
    <Float64 name="mu_d" valueReference="15" description="Dynamic pad friction coefficient (Table 2)" causality="parameter" variability="fixed" start="0.3" min="0.0" max="10.0"/>
    <Float64 name="v_s" valueReference="16" description="Stiction transition speed of the friction curve (not given; about 1 rpm)" causality="parameter" variability="fixed" start="0.1" declaredType="rad/s" min="1e-9" max="1000000.0"/>
    <Float64 name="v_d" valueReference="17" description="Dynamic transition speed of the friction curve (&gt; v_s; not given; about 10 rpm)" causality="parameter" variability="fixed" start="1.0" declaredType="rad/s" min="1e-9" max="1000000.0"/>
    <Float64 name="dp" valueReference="18" description="Pressure drop across the actuator (eq 18 uses MPa; converted)" causality="input" variability="continuous" start="5000000.0" declaredType="Pa"/>
    <Float64 name="omega" valueReference="19" description="BHA speed (default 60 rpm so the pads cycle standalone)" causality="input" variability="continuous" start="6.283185307179586" declaredType="rad/s"/>
    <Float64 name="phi_b" valueReference="20" description="BHA angle (used when kinematics = 1)" causality="input" variability="continuous" start="0.0" declaredType="rad"/>
    <Float64 name="X_a" valueReference="21" description="Master displacement" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="V_a" valueReference="22" description="Master velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m/s"/>
    <Float64 name="X_p" valueReference="23" description="Pad (slave) shift" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="V_p" valueReference="24" description="Pad (slave) velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m/s"/>
    <Float64 name="phi_int" valueReference="25" description="BHA angle integrated from omega (kinematics = 0)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="der(X_a)" valueReference="26" description="Derivative of X_a" causality="local" variability="continuous" initial="calculated" derivative="21" declaredType="m/s"/>
    <Float64 name="der(V_a)" valueReference="27" description="Master acceleration" causality="local" variability="continuous" initial="calculated" derivative="22" declaredType="m/s2"/>
    <Float64 name="der(X_p)" valueReference="28" description="Derivative of X_p" causality="local" variability="continuous" initial="calculated" derivative="23" declaredType="m/s"/>
    <Float64 name="der(V_p)" valueReference="29" description="Pad acceleration" causality="local" variability="continuous" initial="calculated" derivative="24" declaredType="m/s2"/>
    <Float64 name="der(phi_int)" valueReference="30" description="Derivative of phi_int" causality="local" variability="continuous" initial="calculated" derivative="25" declaredType="rad/s"/>
    <Float64 name="T_Y" valueReference="31" description="Pad friction torque on the BHA, -N m(|omega|) R sgn(omega) (eq 13)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="F_steering" valueReference="32" description="Steering force of eq 18 (clamped &gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="N" valueReference="33" description="Normal force of the active pad, F_steering max(0, sin(phase))" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="phase" valueReference="34" description="Pad phase" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="F_w" valueReference="35" description="Pad-wall contact force k_w X_p + c_w V_p" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="f_F" valueReference="36" description="Two-mass frequency of eq 17 (consistent form)" causality="output" variability="continuous" initial="calculated" declaredType="Hz"/>
    <Float64 name="Omega_F" valueReference="37" description="Pad forcing frequency Omega_F of phase_mode 3 (eq 13 time forcing; default 1 Hz)" causality="parameter" variability="fixed" start="6.283185307179586" declaredType="rad/s" min="1e-6" max="100000.0"/>
    <Int32 name="pad_drive" valueReference="38" description="Pad normal force: 0 = static, F_steering max(0, sin(phase)) from eq 18 (the actuator runs beside it with F_a = A_p dp); 1 = actuator, the valve gives F_a = F_steering(dp) max(0, sin(phase)) on the master and N = max(0, k_w X_p + c_w V_p), the pad-wall force out of the actuator's states" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Int32 name="friction_law" valueReference="39" description="Pad friction curve below v_s: 0 = cubic onset (zero slope at 0, a loaded BHA creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s), slope 1.5 mu_s/v_s at 0 (a stop), as BitRock's friction_law" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Float64 name="F_a" valueReference="40" description="Hydraulic force on the master (A_p dp, or the valve-modulated eq-18 force)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="E_act" valueReference="41" description="Actuator energy: kinetic + fluid spring + wall spring" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="P_hyd" valueReference="42" description="Hydraulic input power F_a V_a" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="P_loss" valueReference="43" description="Actuator dissipation c_v V_a^2 + c_w V_p^2 (dE_act/dt = P_hyd - P_loss)" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="der(dp)" valueReference="44" description="Time derivative of dp over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="18" declaredType="Pa/s"/>
    <Float64 name="der(omega)" valueReference="45" description="Time derivative of omega over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="19" declaredType="rad/s/s"/>
    <Float64 name="der(phi_b)" valueReference="46" description="Time derivative of phi_b over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="20" declaredType="rad/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <ContinuousStateDerivative valueReference="26"/>
    <ContinuousStateDerivative valueReference="27"/>
    <ContinuousStateDerivative valueReference="28"/>
    <ContinuousStateDerivative valueReference="29"/>
    <ContinuousStateDerivative valueReference="30"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
  </ModelStructure>
</fmiModelDescription>
