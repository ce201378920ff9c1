<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FluidPipe_N4" guid="{21955c30-c1db-bac1-69d2-4c74b3234da4}" description="Simply supported pipe conveying pulsating fluid, N-mode Galerkin model (seed 001, eqs 5-13). Dimensionless: time is tau = t sqrt(EI/(m_f + m_d))/l^2" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FluidPipe_N4" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FluidPipe_N4" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-8" stepSize="0.005"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent"><Real unit="s"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="n_modes" valueReference="1" description="Number of Galerkin modes N (structural: fixed per binary, it sets the 2N states; build a variant FMU for another N). Seed 001 uses N = 2" causality="parameter" variability="fixed"><Integer start="4" min="4" max="4"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="beta" valueReference="2" description="Mass ratio beta = m_f/(m_f + m_d) (eq 4). Default 0.06: seed Table 1 densities with d_in = 76.8 mm, d_out = 127 mm (the table prints d1 &gt; d2)" causality="parameter" variability="fixed"><Real start="0.06" min="0.0" max="1.0"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="alpha" valueReference="3" description="Dimensionless Kelvin-Voigt damping alpha (eq 4). Default 0.005: chosen, the seed gives no value" causality="parameter" variability="fixed"><Real start="0.005" min="0.0" max="1.0"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="kappa" valueReference="4" description="Mid-plane stretching nonlinearity kappa = A l^2/(2 I) (eq 4). Default 5000: chosen (Table 1 section, span l = 3.7 m)" causality="parameter" variability="fixed"><Real start="5000.0" min="0.0" max="100000000.0"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="xi_a" valueReference="5" description="Position xi_a = x_a/l of cubic constraint a (eqs 2-3). Default 0.3: chosen, the seed gives none" causality="parameter" variability="fixed"><Real start="0.3" min="0.0" max="1.0"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="xi_b" valueReference="6" description="Position xi_b = x_b/l of cubic constraint b (eqs 2-3). Default 0.7: chosen, the seed gives none" causality="parameter" variability="fixed"><Real start="0.7" min="0.0" max="1.0"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="k_a" valueReference="7" description="Cubic stiffness k_a = K_a l^5/(EI) of constraint a (eq 4). Default 0 as seed Figs 3, 4a, 10b" causality="parameter" variability="fixed"><Real start="0.0" min="0.0" max="1000000000.0"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="k_b" valueReference="8" description="Cubic stiffness k_b = K_b l^5/(EI) of constraint b (eq 4). Default 0 as seed Figs 3, 4a, 10b" causality="parameter" variability="fixed"><Real start="0.0" min="0.0" max="1000000000.0"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="flow_mode" valueReference="9" description="Flow source: 0 = pulsating, u = u0 (1 + mu sin(omega tau)) from the inputs u0, mu, omega (seed 001 eq 6); 1 = direct, u and du/dtau from the inputs u_in, u_dot_in" causality="parameter" variability="fixed"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="u0" valueReference="10" description="Mean dimensionless flow speed u0 (eq 6; flow_mode = 0). Default 4, above the divergence speed pi (seed Fig. 10 range 1.5-4.5)" causality="input" variability="continuous"><Real start="4.0"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="mu" valueReference="11" description="Pulsation amplitude mu (eq 6; flow_mode = 0). Default 0.4 (seed Fig. 6 range 0.2-0.6)" causality="input" variability="continuous"><Real start="0.4"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="omega" valueReference="12" description="Pulsation frequency omega per unit tau (eq 6; flow_mode = 0; the phase is omega*tau with the current omega). Default 8: chaotic, seed Fig. 5a" causality="input" variability="continuous"><Real start="8.0"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="u_in" valueReference="13" description="Flow speed u (flow_mode = 1)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="u_dot_in" valueReference="14" description="Flow rate du/dtau (flow_mode = 1; enters through the (1 - xi) du/dtau term of eq 5)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="eta_025" valueReference="15" description="Displacement eta = y/l at xi = 0.25" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="eta_050" valueReference="16" description="Midspan displacement eta at xi = 0.5 (the seed's bifurcation diagrams)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="eta_075" valueReference="17" description="Displacement eta at xi = 0.75" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="eta_dot_050" valueReference="18" description="Midspan velocity d(eta)/dtau at xi = 0.5 (the seed's phase diagrams)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 20 --><ScalarVariable name="eta_a" valueReference="19" description="Displacement eta at constraint a (xi = xi_a)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 21 --><ScalarVariable name="eta_b" valueReference="20" description="Displacement eta at constraint b (xi = xi_b)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 22 --><ScalarVariable name="u" valueReference="21" description="Flow speed u in use (from u0, mu, omega or from u_in)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 23 --><ScalarVariable name="u_dot" valueReference="22" description="Flow rate du/dtau in use" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 24 --><ScalarVariable name="E" valueReference="23" description="Mechanical energy: kinetic + bending + stretching + constraints - u^2 S/2 with the current u (conserved for steady flow and alpha = 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 25 --><ScalarVariable name="P_diss" valueReference="24" description="Power dissipated by Kelvin-Voigt damping (dE/dtau = -P_diss for steady flow)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 26 --><ScalarVariable name="q[1]" valueReference="25" description="Modal coordinate q_1 of mode phi_1 = sqrt(2) sin(1 pi xi) (eq 7)" causality="output" variability="continuous" initial="exact"><Real start="0.01"/></ScalarVariable>
    <!-- index 27 --><ScalarVariable name="q[2]" valueReference="26" description="Modal coordinate q_2 of mode phi_2 = sqrt(2) sin(2 pi xi) (eq 7)" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 28 --><ScalarVariable name="q[3]" valueReference="27" description="Modal coordinate q_3 of mode phi_3 = sqrt(2) sin(3 pi xi) (eq 7)" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 29 --><ScalarVariable name="q[4]" valueReference="28" description="Modal coordinate q_4 of mode phi_4 = sqrt(2) sin(4 pi xi) (eq 7)" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 30 --><ScalarVariable name="q_dot[1]" valueReference="29" description="Modal velocity dq_1/dtau" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 31 --><ScalarVariable name="q_dot[2]" valueReference="30" description="Modal velocity dq_2/dtau" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 32 --><ScalarVariable name="q_dot[3]" valueReference="31" description="Modal velocity dq_3/dtau" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 33 --><ScalarVariable name="q_dot[4]" valueReference="32" description="Modal velocity dq_4/dtau" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 34 --><ScalarVariable name="der(q[1])" valueReference="33" description="dq_1/dtau" causality="local" variability="continuous" initial="calculated"><Real derivative="26"/></ScalarVariable>
    <!-- index 35 --><ScalarVariable name="der(q[2])" valueReference="34" description="dq_2/dtau" causality="local" variability="continuous" initial="calculated"><Real derivative="27"/></ScalarVariable>
    <!-- index 36 --><ScalarVariable name="der(q[3])" valueReference="35" description="dq_3/dtau" causality="local" variability="continuous" initial="calculated"><Real derivative="28"/></ScalarVariable>
    <!-- index 37 --><ScalarVariable name="der(q[4])" valueReference="36" description="dq_4/dtau" causality="local" variability="continuous" initial="calculated"><Real derivative="29"/></ScalarVariable>
    <!-- index 38 --><ScalarVariable name="der(q_dot[1])" valueReference="37" description="Modal acceleration d2q_1/dtau2 (eq 8)" causality="local" variability="continuous" initial="calculated"><Real derivative="30"/></ScalarVariable>
    <!-- index 39 --><ScalarVariable name="der(q_dot[2])" valueReference="38" description="Modal acceleration d2q_2/dtau2 (eq 8)" causality="local" variability="continuous" initial="calculated"><Real derivative="31"/></ScalarVariable>
    <!-- index 40 --><ScalarVariable name="der(q_dot[3])" valueReference="39" description="Modal acceleration d2q_3/dtau2 (eq 8)" causality="local" variability="continuous" initial="calculated"><Real derivative="32"/></ScalarVariable>
    <!-- index 41 --><ScalarVariable name="der(q_dot[4])" valueReference="40" description="Modal acceleration d2q_4/dtau2 (eq 8)" causality="local" variability="continuous" initial="calculated"><Real derivative="33"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
    </Outputs>
    <Derivatives>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
