<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoMassTool" guid="{fef6b6c9-e05b-ba20-76e8-7d60c324d6fa}" description="Bit/pipe two-mass drilling tool with the Morse-cone connection (seed 000, eqs 5-13)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TwoMassTool" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TwoMassTool" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/rad"><BaseUnit m="1" rad="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent"><Real unit="s"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="m1" valueReference="1" description="Bit mass m1 (seed 000 eq 8; small PDC bit, chosen)" causality="parameter" variability="fixed"><Real start="15.0" unit="kg" min="0.001" max="100000.0"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="m2" valueReference="2" description="Pipe mass m2 (seed 000 eq 8; chosen)" causality="parameter" variability="fixed"><Real start="500.0" unit="kg" min="0.001" max="10000000.0"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="J1" valueReference="3" description="Bit moment of inertia J1 (eq 8; chosen)" causality="parameter" variability="fixed"><Real start="0.05" unit="kg.m2" min="1e-6" max="10000.0"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="J2" valueReference="4" description="Pipe moment of inertia J2 (eq 8; chosen)" causality="parameter" variability="fixed"><Real start="2.0" unit="kg.m2" min="1e-6" max="1000000.0"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="k1" valueReference="5" description="Axial stiffness of the bit-pipe thread k1 (eq 9; EA/L of a threaded pin, README)" causality="parameter" variability="fixed"><Real start="1000000000.0" unit="N/m" min="0.0" max="1000000000000.0"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="k2" valueReference="6" description="Axial stiffness pipe-spindle k2 (eq 9; WOB settles in ms, README)" causality="parameter" variability="fixed"><Real start="5000000.0" unit="N/m" min="0.0" max="1000000000000.0"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="c1" valueReference="7" description="Torsional stiffness pipe-spindle c1 (eq 9, acting on phi2 - phi3)" causality="parameter" variability="fixed"><Real start="200.0" unit="N.m/rad" min="0.0" max="10000000000.0"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="c_d" valueReference="8" description="Structural torsional damping c_d (dphi2/dt - w3) in parallel with c1 (not in seed 000: 0 = eq 10; 2: 5 % of critical for the 1.57 Hz mode, README)" causality="parameter" variability="fixed"><Real start="2.0" unit="N.m.s/rad" min="0.0" max="100000000.0"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="alpha1" valueReference="9" description="Relative axial damping bit-pipe alpha1 (eq 10; damping ratio 0.35 of the joint mode, README)" causality="parameter" variability="fixed"><Real start="5000000.0" unit="N.s/m" min="0.0" max="10000000000.0"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="alpha2" valueReference="10" description="Absolute axial damping of the pipe alpha2 (eq 10; mud and wall, README)" causality="parameter" variability="fixed"><Real start="200000.0" unit="N.s/m" min="0.0" max="10000000000.0"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="d" valueReference="11" description="Morse-cone parameter d: x2 - x1 = d (phi2 - phi1) (eq 5)" causality="parameter" variability="fixed"><Real start="0.001" unit="m/rad" min="1e-8" max="1.0"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="baumgarte" valueReference="12" description="Natural frequency of the critically damped Baumgarte drift control (internal constraint)" causality="parameter" variability="fixed"><Real start="50.0" unit="rad/s" min="0.0" max="100000.0"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="constraint" valueReference="13" description="Morse-cone constraint: 0 = internal (λ solved in the FMU, closed form with Baumgarte drift control), 1 = external (λ is the input lambda_in; the master enforces g = 0)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="spindle_mode" valueReference="14" description="Spindle motion: 0 = integrate the speed inputs v3, w3 (standalone, constant speeds by default), 1 = take the positions from the inputs x3, phi3 (coupled to a drill string), 2 = angle from the input phi3, axial position integrated from v3 (a drill string that drives the rotation while the feed is a constant rate of penetration), 3 = angle from the input phi3, axial: constant hook load (the spindle pushes the pipe top with the set force W_set: x3 = x2 + W_set/k2, so k2 transmits W_set at any pipe position)" causality="parameter" variability="fixed"><Integer start="0" min="0" max="3"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="F_bit" valueReference="15" description="Axial force on the bit along +x (= -P of eq 13: a resisting WOB is negative)" causality="input" variability="continuous"><Real start="0.0" unit="N"/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="T_bit" valueReference="16" description="Torque on the bit along +phi (= -M of eq 13: a resisting torque is negative)" causality="input" variability="continuous"><Real start="0.0" unit="N.m"/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="v3" valueReference="17" description="Spindle axial speed (default 10 m/h rate of penetration)" causality="input" variability="continuous"><Real start="0.002777777777777778" unit="m/s"/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="w3" valueReference="18" description="Spindle angular speed (default 60 rpm)" causality="input" variability="continuous"><Real start="6.283185307179586" unit="rad/s"/></ScalarVariable>
    <!-- index 20 --><ScalarVariable name="x3" valueReference="19" description="Spindle axial position (used when spindle_mode = 1)" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 21 --><ScalarVariable name="phi3" valueReference="20" description="Spindle angle (used when spindle_mode = 1 or 2)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 22 --><ScalarVariable name="lambda_in" valueReference="21" description="Morse-cone multiplier lambda (used when constraint = 1)" causality="input" variability="continuous"><Real start="0.0" unit="N"/></ScalarVariable>
    <!-- index 23 --><ScalarVariable name="x1" valueReference="22" description="Bit axial position (positive down)" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 24 --><ScalarVariable name="v1" valueReference="23" description="Bit axial velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <!-- index 25 --><ScalarVariable name="x2" valueReference="24" description="Pipe axial position" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 26 --><ScalarVariable name="v2" valueReference="25" description="Pipe axial velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <!-- index 27 --><ScalarVariable name="phi1" valueReference="26" description="Bit angle" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 28 --><ScalarVariable name="w1" valueReference="27" description="Bit angular velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <!-- index 29 --><ScalarVariable name="phi2" valueReference="28" description="Pipe angle" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 30 --><ScalarVariable name="w2" valueReference="29" description="Pipe angular velocity" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <!-- index 31 --><ScalarVariable name="xs" valueReference="30" description="Spindle axial position integrated from v3 (spindle_mode = 0 or 2)" causality="local" variability="continuous" initial="exact"><Real start="0.0" unit="m"/></ScalarVariable>
    <!-- index 32 --><ScalarVariable name="phis" valueReference="31" description="Spindle angle integrated from w3 (spindle_mode = 0)" causality="local" variability="continuous" initial="exact"><Real start="0.0" unit="rad"/></ScalarVariable>
    <!-- index 33 --><ScalarVariable name="der(x1)" valueReference="32" description="Derivative of x1" causality="local" variability="continuous" initial="calculated"><Real derivative="23" unit="m/s"/></ScalarVariable>
    <!-- index 34 --><ScalarVariable name="der(v1)" valueReference="33" description="Bit axial acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="24" unit="m/s2"/></ScalarVariable>
    <!-- index 35 --><ScalarVariable name="der(x2)" valueReference="34" description="Derivative of x2" causality="local" variability="continuous" initial="calculated"><Real derivative="25" unit="m/s"/></ScalarVariable>
    <!-- index 36 --><ScalarVariable name="der(v2)" valueReference="35" description="Pipe axial acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="26" unit="m/s2"/></ScalarVariable>
    <!-- index 37 --><ScalarVariable name="der(phi1)" valueReference="36" description="Derivative of phi1" causality="local" variability="continuous" initial="calculated"><Real derivative="27" unit="rad/s"/></ScalarVariable>
    <!-- index 38 --><ScalarVariable name="der(w1)" valueReference="37" description="Bit angular acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="28" unit="rad/s2"/></ScalarVariable>
    <!-- index 39 --><ScalarVariable name="der(phi2)" valueReference="38" description="Derivative of phi2" causality="local" variability="continuous" initial="calculated"><Real derivative="29" unit="rad/s"/></ScalarVariable>
    <!-- index 40 --><ScalarVariable name="der(w2)" valueReference="39" description="Pipe angular acceleration" causality="local" variability="continuous" initial="calculated"><Real derivative="30" unit="rad/s2"/></ScalarVariable>
    <!-- index 41 --><ScalarVariable name="der(xs)" valueReference="40" description="Derivative of xs" causality="local" variability="continuous" initial="calculated"><Real derivative="31" unit="m/s"/></ScalarVariable>
    <!-- index 42 --><ScalarVariable name="der(phis)" valueReference="41" description="Derivative of phis" causality="local" variability="continuous" initial="calculated"><Real derivative="32" unit="rad/s"/></ScalarVariable>
    <!-- index 43 --><ScalarVariable name="lambda" valueReference="42" description="Morse-cone multiplier lambda actually applied (eqs 7, 11)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 44 --><ScalarVariable name="g" valueReference="43" description="Constraint residual g = x1 - x2 + d (phi2 - phi1) (eq 11)" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 45 --><ScalarVariable name="g_dot" valueReference="44" description="Rate of the constraint residual" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 46 --><ScalarVariable name="g_ddot" valueReference="45" description="Second derivative of the constraint residual" causality="output" variability="continuous" initial="calculated"><Real unit="m/s2"/></ScalarVariable>
    <!-- index 47 --><ScalarVariable name="F_top" valueReference="46" description="Axial force of the tool on the spindle, k2 (x2 - x3) (positive: tension pulling the spindle down)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 48 --><ScalarVariable name="T_top" valueReference="47" description="Torque of the tool on the spindle, c1 (phi2 - phi3) + c_d (dphi2/dt - w3)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- index 49 --><ScalarVariable name="E_kin" valueReference="48" description="Kinetic energy (eq 8)" causality="output" variability="continuous" initial="calculated"><Real unit="J"/></ScalarVariable>
    <!-- index 50 --><ScalarVariable name="E_pot" valueReference="49" description="Potential energy (eq 9)" causality="output" variability="continuous" initial="calculated"><Real unit="J"/></ScalarVariable>
    <!-- index 51 --><ScalarVariable name="P_diss" valueReference="50" description="Power dissipated by alpha1, alpha2 and c_d" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 52 --><ScalarVariable name="W_set" valueReference="51" description="Set force on the pipe top along +x, spindle_mode = 3 (constant hook load: the weight on bit the driller sets; 5 kN drills the seed-000 bit at 8.5 m/h, 60 rpm, README)" causality="parameter" variability="fixed"><Real start="5000.0" unit="N" min="0.0" max="100000000.0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
    </Outputs>
    <Derivatives>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
