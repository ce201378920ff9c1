<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FluidPipe" instantiationToken="{0361d98d-cffd-fdf1-3caa-3481aeda111d}" description="Simply supported pipe conveying pulsating fluid, N-mode Galerkin model (seed 001, eqs 5-13). Dimensionless: time is tau = t sqrt(EI/(m_f + m_d))/l^2. FMI 3.0: the arrays have n_modes elements, a structural parameter set in Configuration Mode (1..=32)" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="FluidPipe" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="FluidPipe" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-8" stepSize="0.02"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <UInt64 name="n_modes" valueReference="1" description="Number of Galerkin modes N (seed 001 uses N = 2): a structural parameter, set in Configuration Mode; it sizes the modal arrays (2N states)" causality="structuralParameter" variability="fixed" start="2" min="1" max="32"/>
    <Float64 name="beta" valueReference="2" description="Mass ratio beta = m_f/(m_f + m_d) (eq 4). Default 0.06: seed Table 1 densities with d_in = 76.8 mm, d_out = 127 mm (the table prints d1 &gt; d2)" causality="parameter" variability="fixed" start="0.06" min="0.0" max="1.0"/>
    <Float64 name="alpha" valueReference="3" description="Dimensionless Kelvin-Voigt damping alpha (eq 4). Default 0.005: chosen, the seed gives no value" causality="parameter" variability="fixed" start="0.005" min="0.0" max="1.0"/>
    <Float64 name="kappa" valueReference="4" description="Mid-plane stretching nonlinearity kappa = A l^2/(2 I) (eq 4). Default 5000: chosen (Table 1 section, span l = 3.7 m)" causality="parameter" variability="fixed" start="5000.0" min="0.0" max="100000000.0"/>
    <Float64 name="xi_a" valueReference="5" description="Position xi_a = x_a/l of cubic constraint a (eqs 2-3). Default 0.3: chosen, the seed gives none" causality="parameter" variability="fixed" start="0.3" min="0.0" max="1.0"/>
    <Float64 name="xi_b" valueReference="6" description="Position xi_b = x_b/l of cubic constraint b (eqs 2-3). Default 0.7: chosen, the seed gives none" causality="parameter" variability="fixed" start="0.7" min="0.0" max="1.0"/>
    <Float64 name="k_a" valueReference="7" description="Cubic stiffness k_a = K_a l^5/(EI) of constraint a (eq 4). Default 0 as seed Figs 3, 4a, 10b" causality="parameter" variability="fixed" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="k_b" valueReference="8" description="Cubic stiffness k_b = K_b l^5/(EI) of constraint b (eq 4). Default 0 as seed Figs 3, 4a, 10b" causality="parameter" variability="fixed" start="0.0" min="0.0" max="1000000000.0"/>
    <Int32 name="flow_mode" valueReference="9" description="Flow source: 0 = pulsating, u = u0 (1 + mu sin(omega tau)) from the inputs u0, mu, omega (seed 001 eq 6); 1 = direct, u and du/dtau from the inputs u_in, u_dot_in" causality="parameter" variability="fixed" start="0" min="0" max="1"/>
    <Float64 name="u0" valueReference="10" description="Mean dimensionless flow speed u0 (eq 6; flow_mode = 0). Default 4, above the divergence speed pi (seed Fig. 10 range 1.5-4.5)" causality="input" variability="continuous" start="4.0"/>
    <Float64 name="mu" valueReference="11" description="Pulsation amplitude mu (eq 6; flow_mode = 0). Default 0.4 (seed Fig. 6 range 0.2-0.6)" causality="input" variability="continuous" start="0.4"/>
    <Float64 name="omega" valueReference="12" description="Pulsation frequency omega per unit tau (eq 6; flow_mode = 0; the phase is omega*tau with the current omega). Default 8: chaotic, seed Fig. 5a" causality="input" variability="continuous" start="8.0"/>
    <Float64 name="u_in" valueReference="13" description="Flow speed u (flow_mode = 1)" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u_dot_in" valueReference="14" description="Flow rate du/dtau (flow_mode = 1; enters through the (1 - xi) du/dtau term of eq 5)" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="eta_025" valueReference="15" description="Displacement eta = y/l at xi = 0.25" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eta_050" valueReference="16" description="Midspan displacement eta at xi = 0.5 (the seed's bifurcation diagrams)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eta_075" valueReference="17" description="Displacement eta at xi = 0.75" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eta_dot_050" valueReference="18" description="Midspan velocity d(eta)/dtau at xi = 0.5 (the seed's phase diagrams)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eta_a" valueReference="19" description="Displacement eta at constraint a (xi = xi_a)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eta_b" valueReference="20" description="Displacement eta at constraint b (xi = xi_b)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="u" valueReference="21" description="Flow speed u in use (from u0, mu, omega or from u_in)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="u_dot" valueReference="22" description="Flow rate du/dtau in use" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="E" valueReference="23" description="Mechanical energy: kinetic + bending + stretching + constraints - u^2 S/2 with the current u (conserved for steady flow and alpha = 0)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="P_diss" valueReference="24" description="Power dissipated by Kelvin-Voigt damping (dE/dtau = -P_diss for steady flow)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="q" valueReference="25" description="Modal coordinates q_1 ... q_N of the modes phi_r = sqrt(2) sin(r pi xi) (eq 7)" causality="output" variability="continuous" initial="exact" start="0.01 0.0">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="q_dot" valueReference="27" description="Modal velocities dq_r/dtau" causality="output" variability="continuous" initial="exact" start="0.0 0.0">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="der(q)" valueReference="29" description="dq_r/dtau" causality="local" variability="continuous" initial="calculated" derivative="25">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="der(q_dot)" valueReference="31" description="Modal accelerations d2q_r/dtau2 (eq 8)" causality="local" variability="continuous" initial="calculated" derivative="27">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="der(u0)" valueReference="33" description="Time derivative of u0 over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="10"/>
    <Float64 name="der(mu)" valueReference="34" description="Time derivative of mu over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="11"/>
    <Float64 name="der(omega)" valueReference="35" description="Time derivative of omega over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="12"/>
    <Float64 name="der(u_in)" valueReference="36" description="Time derivative of u_in over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="13"/>
    <Float64 name="der(u_dot_in)" valueReference="37" description="Time derivative of u_dot_in over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="14"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="27"/>
    <ContinuousStateDerivative valueReference="29"/>
    <ContinuousStateDerivative valueReference="31"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="31"/>
  </ModelStructure>
</fmiModelDescription>
