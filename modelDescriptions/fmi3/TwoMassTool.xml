<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TwoMassTool" instantiationToken="{5d46e36e-eca3-a302-ac8a-3865e74842d0}" description="Bit/pipe two-mass drilling tool with the Morse-cone connection (seed 000, eqs 5-13)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="TwoMassTool" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="TwoMassTool" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/s"><BaseUnit kg="1" m="1" s="-3"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/rad"><BaseUnit m="1" rad="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s/s"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s/s"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.m/s" unit="N.m/s"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N/s" unit="N/s"/>
    <Float64Type name="W" unit="W"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/rad" unit="m/rad"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s/s" unit="m/s/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s/s" unit="rad/s/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="m1" valueReference="1" description="Bit mass m1 (seed 000 eq 8; small PDC bit, chosen)" causality="parameter" variability="fixed" start="15.0" declaredType="kg" min="0.001" max="100000.0"/>
    <Float64 name="m2" valueReference="2" description="Pipe mass m2 (seed 000 eq 8; chosen)" causality="parameter" variability="fixed" start="500.0" declaredType="kg" min="0.001" max="10000000.0"/>
    <Float64 name="J1" valueReference="3" description="Bit moment of inertia J1 (eq 8; chosen)" causality="parameter" variability="fixed" start="0.05" declaredType="kg.m2" min="1e-6" max="10000.0"/>
    <Float64 name="J2" valueReference="4" description="Pipe moment of inertia J2 (eq 8; chosen)" causality="parameter" variability="fixed" start="2.0" declaredType="kg.m2" min="1e-6" max="1000000.0"/>
    <Float64 name="k1" valueReference="5" description="Axial stiffness of the bit-pipe thread k1 (eq 9; EA/L of a threaded pin, README)" causality="parameter" variability="fixed" start="1000000000.0" declaredType="N/m" min="0.0" max="1000000000000.0"/>
    <Float64 name="k2" valueReference="6" description="Axial stiffness pipe-spindle k2 (eq 9; WOB settles in ms, README)" causality="parameter" variability="fixed" start="5000000.0" declaredType="N/m" min="0.0" max="1000000000000.0"/>
    <Float64 name="c1" valueReference="7" description="Torsional stiffness pipe-spindle c1 (eq 9, acting on phi2 - phi3)" causality="parameter" variability="fixed" start="200.0" declaredType="N.m/rad" min="0.0" max="10000000000.0"/>
    <Float64 name="c_d" valueReference="8" description="Structural torsional damping c_d (dphi2/dt - w3) in parallel with c1 (not in seed 000: 0 = eq 10; 2: 5 % of critical for the 1.57 Hz mode, README)" causality="parameter" variability="fixed" start="2.0" declaredType="N.m.s/rad" min="0.0" max="100000000.0"/>
    <Float64 name="alpha1" valueReference="9" description="Relative axial damping bit-pipe alpha1 (eq 10; damping ratio 0.35 of the joint mode, README)" causality="parameter" variability="fixed" start="5000000.0" declaredType="N.s/m" min="0.0" max="10000000000.0"/>
    <Float64 name="alpha2" valueReference="10" description="Absolute axial damping of the pipe alpha2 (eq 10; mud and wall, README)" causality="parameter" variability="fixed" start="200000.0" declaredType="N.s/m" min="0.0" max="10000000000.0"/>
    <Float64 name="d" valueReference="11" description="Morse-cone parameter d: x2 - x1 = d (phi2 - phi1) (eq 5)" causality="parameter" variability="fixed" start="0.001" declaredType="m/rad" min="1e-8" max="1.0"/>
    <Float64 name="baumgarte" valueReference="12" description="Natural frequency of the critically damped Baumgarte drift control (internal constraint)" causality="parameter" variability="fixed" start="50.0" declaredType="rad/s" min="0.0" max="100000.0"/>
    <Int32 name="constraint" valueReference="13" description="Morse-cone constraint: 0 = internal (λ solved in the FMU, closed form with Baumgarte drift control), 1 = external (λ is the input lambda_in; the master enforces g = 0)" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Int32 name="spindle_mode" valueReference="14" description="Spindle motion: 0 = integrate the speed inputs v3, w3 (standalone, constant speeds by default), 1 = take the positions from the inputs x3, phi3 (coupled to a drill string), 2 = angle from the input phi3, axial position integrated from v3 (a drill string that drives the rotation while the feed is a constant rate of penetration), 3 = angle from the input phi3, axial: constant hook load (the spindle pushes the pipe top with the set force W_set: x3 = x2 + W_set/k2, so k2 transmits W_set at any pipe position)" causality="parameter" variability="fixed" start="0" min="0" max="3"/>
    <Float64 name="F_bit" valueReference="15" description="Axial force on the bit along +x (= -P of eq 13: a resisting WOB is negative)" causality="input" variability="continuous" start="0.0" declaredType="N"/>
    <Float64 name="T_bit" valueReference="16" description="Torque on the bit along +phi (= -M of eq 13: a resisting torque is negative)" causality="input" variability="continuous" start="0.0" declaredType="N.m"/>
    <Float64 name="v3" valueReference="17" description="Spindle axial speed (default 10 m/h rate of penetration)" causality="input" variability="continuous" start="0.002777777777777778" declaredType="m/s"/>
    <Float64 name="w3" valueReference="18" description="Spindle angular speed (default 60 rpm)" causality="input" variability="continuous" start="6.283185307179586" declaredType="rad/s"/>
    <Float64 name="x3" valueReference="19" description="Spindle axial position (used when spindle_mode = 1)" causality="input" variability="continuous" start="0.0" declaredType="m"/>
    <Float64 name="phi3" valueReference="20" description="Spindle angle (used when spindle_mode = 1 or 2)" causality="input" variability="continuous" start="0.0" declaredType="rad"/>
    <Float64 name="lambda_in" valueReference="21" description="Morse-cone multiplier lambda (used when constraint = 1)" causality="input" variability="continuous" start="0.0" declaredType="N"/>
    <Float64 name="x1" valueReference="22" description="Bit axial position (positive down)" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="v1" valueReference="23" description="Bit axial velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m/s"/>
    <Float64 name="x2" valueReference="24" description="Pipe axial position" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="v2" valueReference="25" description="Pipe axial velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="m/s"/>
    <Float64 name="phi1" valueReference="26" description="Bit angle" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="w1" valueReference="27" description="Bit angular velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="phi2" valueReference="28" description="Pipe angle" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="w2" valueReference="29" description="Pipe angular velocity" causality="output" variability="continuous" initial="exact" start="0.0" declaredType="rad/s"/>
    <Float64 name="xs" valueReference="30" description="Spindle axial position integrated from v3 (spindle_mode = 0 or 2)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="m"/>
    <Float64 name="phis" valueReference="31" description="Spindle angle integrated from w3 (spindle_mode = 0)" causality="local" variability="continuous" initial="exact" start="0.0" declaredType="rad"/>
    <Float64 name="der(x1)" valueReference="32" description="Derivative of x1" causality="local" variability="continuous" initial="calculated" derivative="22" declaredType="m/s"/>
    <Float64 name="der(v1)" valueReference="33" description="Bit axial acceleration" causality="local" variability="continuous" initial="calculated" derivative="23" declaredType="m/s2"/>
    <Float64 name="der(x2)" valueReference="34" description="Derivative of x2" causality="local" variability="continuous" initial="calculated" derivative="24" declaredType="m/s"/>
    <Float64 name="der(v2)" valueReference="35" description="Pipe axial acceleration" causality="local" variability="continuous" initial="calculated" derivative="25" declaredType="m/s2"/>
    <Float64 name="der(phi1)" valueReference="36" description="Derivative of phi1" causality="local" variability="continuous" initial="calculated" derivative="26" declaredType="rad/s"/>
    <Float64 name="der(w1)" valueReference="37" description="Bit angular acceleration" causality="local" variability="continuous" initial="calculated" derivative="27" declaredType="rad/s2"/>
    <Float64 name="der(phi2)" valueReference="38" description="Derivative of phi2" causality="local" variability="continuous" initial="calculated" derivative="28" declaredType="rad/s"/>
    <Float64 name="der(w2)" valueReference="39" description="Pipe angular acceleration" causality="local" variability="continuous" initial="calculated" derivative="29" declaredType="rad/s2"/>
    <Float64 name="der(xs)" valueReference="40" description="Derivative of xs" causality="local" variability="continuous" initial="calculated" derivative="30" declaredType="m/s"/>
    <Float64 name="der(phis)" valueReference="41" description="Derivative of phis" causality="local" variability="continuous" initial="calculated" derivative="31" declaredType="rad/s"/>
    <Float64 name="lambda" valueReference="42" description="Morse-cone multiplier lambda actually applied (eqs 7, 11)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="g" valueReference="43" description="Constraint residual g = x1 - x2 + d (phi2 - phi1) (eq 11)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="g_dot" valueReference="44" description="Rate of the constraint residual" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="g_ddot" valueReference="45" description="Second derivative of the constraint residual" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="F_top" valueReference="46" description="Axial force of the tool on the spindle, k2 (x2 - x3) (positive: tension pulling the spindle down)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="T_top" valueReference="47" description="Torque of the tool on the spindle, c1 (phi2 - phi3) + c_d (dphi2/dt - w3)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="E_kin" valueReference="48" description="Kinetic energy (eq 8)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="E_pot" valueReference="49" description="Potential energy (eq 9)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="P_diss" valueReference="50" description="Power dissipated by alpha1, alpha2 and c_d" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="W_set" valueReference="51" description="Set force on the pipe top along +x, spindle_mode = 3 (constant hook load: the weight on bit the driller sets; 5 kN drills the seed-000 bit at 8.5 m/h, 60 rpm, README)" causality="parameter" variability="fixed" start="5000.0" declaredType="N" min="0.0" max="100000000.0"/>
    <Float64 name="der(F_bit)" valueReference="52" description="Time derivative of F_bit over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="15" declaredType="N/s"/>
    <Float64 name="der(T_bit)" valueReference="53" description="Time derivative of T_bit over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="16" declaredType="N.m/s"/>
    <Float64 name="der(v3)" valueReference="54" description="Time derivative of v3 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="17" declaredType="m/s/s"/>
    <Float64 name="der(w3)" valueReference="55" description="Time derivative of w3 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="18" declaredType="rad/s/s"/>
    <Float64 name="der(x3)" valueReference="56" description="Time derivative of x3 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="19" declaredType="m/s"/>
    <Float64 name="der(phi3)" valueReference="57" description="Time derivative of phi3 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="20" declaredType="rad/s"/>
    <Float64 name="der(lambda_in)" valueReference="58" description="Time derivative of lambda_in over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="21" declaredType="N/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <ContinuousStateDerivative valueReference="32"/>
    <ContinuousStateDerivative valueReference="33"/>
    <ContinuousStateDerivative valueReference="34"/>
    <ContinuousStateDerivative valueReference="35"/>
    <ContinuousStateDerivative valueReference="36"/>
    <ContinuousStateDerivative valueReference="37"/>
    <ContinuousStateDerivative valueReference="38"/>
    <ContinuousStateDerivative valueReference="39"/>
    <ContinuousStateDerivative valueReference="40"/>
    <ContinuousStateDerivative valueReference="41"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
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
  </ModelStructure>
</fmiModelDescription>
