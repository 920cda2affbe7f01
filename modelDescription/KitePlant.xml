<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="KitePlant" guid="{ae41be9c-4233-4b2e-5320-5d9fafdba300}" description="Rigid ocean kite with per-surface hydrodynamics, lumped-mass tether, winch and power (paper section 2)" author="ocean-kite FMU developers" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="KitePlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="A trace of every FMI function call"/>
    <Category name="logAll" description="Every category above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="tether.initial_length" valueReference="0" description="unspooled tether length at t = 0 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="125.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="init.elevation" valueReference="1" description="initial elevation of the bridle, atan2(z, sqrt(x^2+y^2))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="init.azimuth" valueReference="2" description="initial azimuth of the bridle, atan2(y, x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="init.speed" valueReference="3" description="initial kite speed, along increasing azimuth in the tangent plane (default (11.5/2)*1.43)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="8.2225"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="vehicle.mass" valueReference="4" description="kite mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="945.35"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="vehicle.Ixx" valueReference="5" description="moment of inertia about body x (aft), about the CM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="6303.08"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="vehicle.Iyy" valueReference="6" description="moment of inertia about body y (starboard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2080.666"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="vehicle.Izz" valueReference="7" description="moment of inertia about body z (up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="8320.37"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="vehicle.Ixz" valueReference="8" description="product of inertia sum(m x z); the tensor holds -Ixz off the diagonal (Ixy = Iyz = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="81.875"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="vehicle.fluid_density" valueReference="9" description="water density (kite, buoyancy and tether)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1000.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vehicle.buoyancy_factor" valueReference="10" description="buoyancy / weight (1 = neutrally buoyant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="vehicle.buoyancy_centre_x" valueReference="11" description="centre of buoyancy, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="vehicle.buoyancy_centre_y" valueReference="12" description="centre of buoyancy, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="vehicle.buoyancy_centre_z" valueReference="13" description="centre of buoyancy, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="vehicle.gravity" valueReference="14" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="vehicle.tether_attachment_x" valueReference="15" description="bridle point, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="vehicle.tether_attachment_y" valueReference="16" description="bridle point, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="vehicle.tether_attachment_z" valueReference="17" description="bridle point, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="vehicle.portWing.ac_x" valueReference="18" description="portWing aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.44372"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="vehicle.portWing.ac_y" valueReference="19" description="portWing aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-2.5"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="vehicle.portWing.ac_z" valueReference="20" description="portWing aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0873"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="vehicle.portWing.roll" valueReference="21" description="portWing surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.03490658503988659"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="vehicle.portWing.area" valueReference="22" description="portWing reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="vehicle.stbdWing.ac_x" valueReference="23" description="stbdWing aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.44372"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="vehicle.stbdWing.ac_y" valueReference="24" description="stbdWing aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.5"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="vehicle.stbdWing.ac_z" valueReference="25" description="stbdWing aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0873"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="vehicle.stbdWing.roll" valueReference="26" description="stbdWing surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.03490658503988659"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="vehicle.stbdWing.area" valueReference="27" description="stbdWing reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="vehicle.hStab.ac_x" valueReference="28" description="hStab aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="6.125"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="vehicle.hStab.ac_y" valueReference="29" description="hStab aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="vehicle.hStab.ac_z" valueReference="30" description="hStab aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="vehicle.hStab.roll" valueReference="31" description="hStab surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="vehicle.hStab.area" valueReference="32" description="hStab reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="vehicle.vStab.ac_x" valueReference="33" description="vStab aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="6.40295"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="vehicle.vStab.ac_y" valueReference="34" description="vStab aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="vehicle.vStab.ac_z" valueReference="35" description="vStab aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="vehicle.vStab.roll" valueReference="36" description="vStab surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="vehicle.vStab.area" valueReference="37" description="vStab reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="vehicle.aileron.limit" valueReference="38" description="aileron deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="vehicle.aileron.dCL_a2" valueReference="39" description="aileron lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-6.4e-8"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="vehicle.aileron.dCL_a1" valueReference="40" description="aileron lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.018974"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="vehicle.aileron.dCD_a2" valueReference="41" description="aileron drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="4.84e-5"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="vehicle.aileron.dCD_a1" valueReference="42" description="aileron drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00035"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="vehicle.elevator.limit" valueReference="43" description="elevator deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="vehicle.elevator.dCL_a2" valueReference="44" description="elevator lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="6.6e-9"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="vehicle.elevator.dCL_a1" valueReference="45" description="elevator lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0084464"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="vehicle.elevator.dCD_a2" valueReference="46" description="elevator drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.758e-5"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="vehicle.elevator.dCD_a1" valueReference="47" description="elevator drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0007757"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="vehicle.rudder.limit" valueReference="48" description="rudder deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="vehicle.rudder.dCL_a2" valueReference="49" description="rudder lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="vehicle.rudder.dCL_a1" valueReference="50" description="rudder lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0038157"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="vehicle.rudder.dCD_a2" valueReference="51" description="rudder drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.178e-5"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="vehicle.rudder.dCD_a1" valueReference="52" description="rudder drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="tether.diameter" valueReference="53" description="tether diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0144"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="tether.youngs_modulus" valueReference="54" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="50000000000.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="tether.density" valueReference="55" description="tether material density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1300.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="tether.cd_normal" valueReference="56" description="normal drag coefficient of a link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="tether.damping_ratio" valueReference="57" description="zeta of c = 2 zeta sqrt(k m_kite), k = EA/L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="tether.max_strain" valueReference="58" description="link strain beyond which the tether counts as snapped (fmi2Discard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="winch.time_constant" valueReference="59" description="first-order lag from ctrl.winch_speed to winch.speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="winch.max_speed" valueReference="60" description="limit of |ctrl.winch_speed| (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="winch.max_accel" valueReference="61" description="limit of |d winch.speed/dt| (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="site.origin_depth" valueReference="62" description="depth of the ground-frame origin below the sea surface: depth = origin_depth - z; set it to the flow FMU&apos;s origin_depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="site.water_depth" valueReference="63" description="depth of the seabed below the sea surface (&gt;= site.origin_depth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="solver.max_step" valueReference="64" description="largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0033333333333333335" min="1e-6"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="tether.links" valueReference="65" description="number of tether links N (query points 6..5+N are their midpoints)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="1" max="27"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="solver.method" valueReference="66" description="0 = ROS2 (2nd-order Rosenbrock-W, implicit in the tether), 1 = explicit RK4, 2 = linearly implicit Euler" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="hydro.added_mass" valueReference="67" description="strip-theory added mass of the four surfaces on the kite&apos;s translational and rotational accelerations (equations in the FMU documentation)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="vehicle.surface_file" valueReference="68" description="lift/drag table of the four surfaces (CSV, format of data/kite/surfaces_avl.csv): a file name in the FMU&apos;s resources, or a path" causality="parameter" variability="fixed" initial="exact">
      <String start="surfaces_avl.csv"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="vehicle.dynamic_pressure" valueReference="69" description="flow whose dynamic pressure loads a surface: `crossflow` (the flow normal to its span; the tables are for zero side-slip) or `total` (the whole apparent flow, the reference code&apos;s form)" causality="parameter" variability="fixed" initial="exact">
      <String start="crossflow"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="tether.drag_model" valueReference="70" description="drag on a link: `crossflow` (0.5 rho Cd d l |v_n| v_n, the flow normal to the link) or `reference` (the reference code&apos;s 0.5 rho Cd d l |e x v| v along the flow, with a spurious axial part)" causality="parameter" variability="fixed" initial="exact">
      <String start="crossflow"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="tether.damper" valueReference="71" description="what a link&apos;s damper resists: `strain_rate` (dl/dt - L&apos;/N, the link&apos;s elongation less the rest length the winch pays out) or `elongation_rate` (dl/dt, the reference code&apos;s form)" causality="parameter" variability="fixed" initial="exact">
      <String start="strain_rate"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="flow[1].u" valueReference="72" description="flow velocity at query point 1, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="flow[1].v" valueReference="73" description="flow velocity at query point 1, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="flow[1].w" valueReference="74" description="flow velocity at query point 1, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="flow[2].u" valueReference="75" description="flow velocity at query point 2, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="flow[2].v" valueReference="76" description="flow velocity at query point 2, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="flow[2].w" valueReference="77" description="flow velocity at query point 2, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="flow[3].u" valueReference="78" description="flow velocity at query point 3, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="flow[3].v" valueReference="79" description="flow velocity at query point 3, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="flow[3].w" valueReference="80" description="flow velocity at query point 3, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="flow[4].u" valueReference="81" description="flow velocity at query point 4, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="flow[4].v" valueReference="82" description="flow velocity at query point 4, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="flow[4].w" valueReference="83" description="flow velocity at query point 4, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="flow[5].u" valueReference="84" description="flow velocity at query point 5, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="flow[5].v" valueReference="85" description="flow velocity at query point 5, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="flow[5].w" valueReference="86" description="flow velocity at query point 5, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="flow[6].u" valueReference="87" description="flow velocity at query point 6, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="flow[6].v" valueReference="88" description="flow velocity at query point 6, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="flow[6].w" valueReference="89" description="flow velocity at query point 6, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="flow[7].u" valueReference="90" description="flow velocity at query point 7, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="flow[7].v" valueReference="91" description="flow velocity at query point 7, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="flow[7].w" valueReference="92" description="flow velocity at query point 7, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="flow[8].u" valueReference="93" description="flow velocity at query point 8, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="flow[8].v" valueReference="94" description="flow velocity at query point 8, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="flow[8].w" valueReference="95" description="flow velocity at query point 8, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="flow[9].u" valueReference="96" description="flow velocity at query point 9, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="flow[9].v" valueReference="97" description="flow velocity at query point 9, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="flow[9].w" valueReference="98" description="flow velocity at query point 9, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="flow[10].u" valueReference="99" description="flow velocity at query point 10, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="flow[10].v" valueReference="100" description="flow velocity at query point 10, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="flow[10].w" valueReference="101" description="flow velocity at query point 10, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="flow[11].u" valueReference="102" description="flow velocity at query point 11, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="flow[11].v" valueReference="103" description="flow velocity at query point 11, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="flow[11].w" valueReference="104" description="flow velocity at query point 11, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="flow[12].u" valueReference="105" description="flow velocity at query point 12, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="flow[12].v" valueReference="106" description="flow velocity at query point 12, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="flow[12].w" valueReference="107" description="flow velocity at query point 12, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="flow[13].u" valueReference="108" description="flow velocity at query point 13, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="flow[13].v" valueReference="109" description="flow velocity at query point 13, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="flow[13].w" valueReference="110" description="flow velocity at query point 13, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="flow[14].u" valueReference="111" description="flow velocity at query point 14, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="flow[14].v" valueReference="112" description="flow velocity at query point 14, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="flow[14].w" valueReference="113" description="flow velocity at query point 14, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="flow[15].u" valueReference="114" description="flow velocity at query point 15, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="flow[15].v" valueReference="115" description="flow velocity at query point 15, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="flow[15].w" valueReference="116" description="flow velocity at query point 15, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="flow[16].u" valueReference="117" description="flow velocity at query point 16, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="flow[16].v" valueReference="118" description="flow velocity at query point 16, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="flow[16].w" valueReference="119" description="flow velocity at query point 16, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="flow[17].u" valueReference="120" description="flow velocity at query point 17, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="flow[17].v" valueReference="121" description="flow velocity at query point 17, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="flow[17].w" valueReference="122" description="flow velocity at query point 17, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="flow[18].u" valueReference="123" description="flow velocity at query point 18, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="flow[18].v" valueReference="124" description="flow velocity at query point 18, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="flow[18].w" valueReference="125" description="flow velocity at query point 18, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="flow[19].u" valueReference="126" description="flow velocity at query point 19, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="flow[19].v" valueReference="127" description="flow velocity at query point 19, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="flow[19].w" valueReference="128" description="flow velocity at query point 19, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="flow[20].u" valueReference="129" description="flow velocity at query point 20, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="flow[20].v" valueReference="130" description="flow velocity at query point 20, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="flow[20].w" valueReference="131" description="flow velocity at query point 20, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="flow[21].u" valueReference="132" description="flow velocity at query point 21, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="flow[21].v" valueReference="133" description="flow velocity at query point 21, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="flow[21].w" valueReference="134" description="flow velocity at query point 21, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="flow[22].u" valueReference="135" description="flow velocity at query point 22, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="flow[22].v" valueReference="136" description="flow velocity at query point 22, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="flow[22].w" valueReference="137" description="flow velocity at query point 22, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="flow[23].u" valueReference="138" description="flow velocity at query point 23, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="flow[23].v" valueReference="139" description="flow velocity at query point 23, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="flow[23].w" valueReference="140" description="flow velocity at query point 23, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="flow[24].u" valueReference="141" description="flow velocity at query point 24, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="flow[24].v" valueReference="142" description="flow velocity at query point 24, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="flow[24].w" valueReference="143" description="flow velocity at query point 24, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="flow[25].u" valueReference="144" description="flow velocity at query point 25, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="flow[25].v" valueReference="145" description="flow velocity at query point 25, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="flow[25].w" valueReference="146" description="flow velocity at query point 25, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="flow[26].u" valueReference="147" description="flow velocity at query point 26, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="flow[26].v" valueReference="148" description="flow velocity at query point 26, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="flow[26].w" valueReference="149" description="flow velocity at query point 26, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="flow[27].u" valueReference="150" description="flow velocity at query point 27, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="flow[27].v" valueReference="151" description="flow velocity at query point 27, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="flow[27].w" valueReference="152" description="flow velocity at query point 27, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="flow[28].u" valueReference="153" description="flow velocity at query point 28, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="flow[28].v" valueReference="154" description="flow velocity at query point 28, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="flow[28].w" valueReference="155" description="flow velocity at query point 28, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="flow[29].u" valueReference="156" description="flow velocity at query point 29, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="flow[29].v" valueReference="157" description="flow velocity at query point 29, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="flow[29].w" valueReference="158" description="flow velocity at query point 29, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="flow[30].u" valueReference="159" description="flow velocity at query point 30, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="flow[30].v" valueReference="160" description="flow velocity at query point 30, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="flow[30].w" valueReference="161" description="flow velocity at query point 30, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="flow[31].u" valueReference="162" description="flow velocity at query point 31, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="flow[31].v" valueReference="163" description="flow velocity at query point 31, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="flow[31].w" valueReference="164" description="flow velocity at query point 31, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="flow[32].u" valueReference="165" description="flow velocity at query point 32, ground-frame x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="flow[32].v" valueReference="166" description="flow velocity at query point 32, ground-frame y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="flow[32].w" valueReference="167" description="flow velocity at query point 32, ground-frame z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="ctrl.aileron" valueReference="168" description="aileron deflection (sign convention in the documentation), clipped to vehicle.aileron.limit" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="ctrl.elevator" valueReference="169" description="elevator deflection (sign convention in the documentation), clipped to vehicle.elevator.limit" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="ctrl.rudder" valueReference="170" description="rudder deflection (sign convention in the documentation), clipped to vehicle.rudder.limit" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="ctrl.winch_speed" valueReference="171" description="commanded spool speed, + = out" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="query[1].x" valueReference="172" description="query point 1, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="query[1].y" valueReference="173" description="query point 1, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="query[1].z" valueReference="174" description="query point 1, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="query[2].x" valueReference="175" description="query point 2, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="query[2].y" valueReference="176" description="query point 2, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="query[2].z" valueReference="177" description="query point 2, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="query[3].x" valueReference="178" description="query point 3, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="query[3].y" valueReference="179" description="query point 3, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="query[3].z" valueReference="180" description="query point 3, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="query[4].x" valueReference="181" description="query point 4, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="query[4].y" valueReference="182" description="query point 4, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="query[4].z" valueReference="183" description="query point 4, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="query[5].x" valueReference="184" description="query point 5, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="query[5].y" valueReference="185" description="query point 5, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="query[5].z" valueReference="186" description="query point 5, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="query[6].x" valueReference="187" description="query point 6, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="query[6].y" valueReference="188" description="query point 6, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="query[6].z" valueReference="189" description="query point 6, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="query[7].x" valueReference="190" description="query point 7, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="query[7].y" valueReference="191" description="query point 7, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="query[7].z" valueReference="192" description="query point 7, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="query[8].x" valueReference="193" description="query point 8, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="query[8].y" valueReference="194" description="query point 8, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="query[8].z" valueReference="195" description="query point 8, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="query[9].x" valueReference="196" description="query point 9, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="query[9].y" valueReference="197" description="query point 9, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="query[9].z" valueReference="198" description="query point 9, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="query[10].x" valueReference="199" description="query point 10, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="query[10].y" valueReference="200" description="query point 10, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="query[10].z" valueReference="201" description="query point 10, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="query[11].x" valueReference="202" description="query point 11, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="query[11].y" valueReference="203" description="query point 11, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="query[11].z" valueReference="204" description="query point 11, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="query[12].x" valueReference="205" description="query point 12, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="query[12].y" valueReference="206" description="query point 12, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="query[12].z" valueReference="207" description="query point 12, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="query[13].x" valueReference="208" description="query point 13, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="query[13].y" valueReference="209" description="query point 13, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="query[13].z" valueReference="210" description="query point 13, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="query[14].x" valueReference="211" description="query point 14, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="query[14].y" valueReference="212" description="query point 14, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="query[14].z" valueReference="213" description="query point 14, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="query[15].x" valueReference="214" description="query point 15, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="query[15].y" valueReference="215" description="query point 15, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="query[15].z" valueReference="216" description="query point 15, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="query[16].x" valueReference="217" description="query point 16, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="query[16].y" valueReference="218" description="query point 16, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="query[16].z" valueReference="219" description="query point 16, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="query[17].x" valueReference="220" description="query point 17, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="query[17].y" valueReference="221" description="query point 17, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="query[17].z" valueReference="222" description="query point 17, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="query[18].x" valueReference="223" description="query point 18, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="query[18].y" valueReference="224" description="query point 18, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="query[18].z" valueReference="225" description="query point 18, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="query[19].x" valueReference="226" description="query point 19, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="query[19].y" valueReference="227" description="query point 19, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="query[19].z" valueReference="228" description="query point 19, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="query[20].x" valueReference="229" description="query point 20, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="query[20].y" valueReference="230" description="query point 20, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="query[20].z" valueReference="231" description="query point 20, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="query[21].x" valueReference="232" description="query point 21, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="query[21].y" valueReference="233" description="query point 21, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="query[21].z" valueReference="234" description="query point 21, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="query[22].x" valueReference="235" description="query point 22, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="query[22].y" valueReference="236" description="query point 22, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="query[22].z" valueReference="237" description="query point 22, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="query[23].x" valueReference="238" description="query point 23, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="query[23].y" valueReference="239" description="query point 23, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="query[23].z" valueReference="240" description="query point 23, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="query[24].x" valueReference="241" description="query point 24, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="query[24].y" valueReference="242" description="query point 24, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="query[24].z" valueReference="243" description="query point 24, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="query[25].x" valueReference="244" description="query point 25, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="query[25].y" valueReference="245" description="query point 25, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="query[25].z" valueReference="246" description="query point 25, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="query[26].x" valueReference="247" description="query point 26, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="query[26].y" valueReference="248" description="query point 26, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="query[26].z" valueReference="249" description="query point 26, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="query[27].x" valueReference="250" description="query point 27, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="query[27].y" valueReference="251" description="query point 27, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="query[27].z" valueReference="252" description="query point 27, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="query[28].x" valueReference="253" description="query point 28, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="query[28].y" valueReference="254" description="query point 28, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="query[28].z" valueReference="255" description="query point 28, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="query[29].x" valueReference="256" description="query point 29, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="query[29].y" valueReference="257" description="query point 29, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="query[29].z" valueReference="258" description="query point 29, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="query[30].x" valueReference="259" description="query point 30, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="query[30].y" valueReference="260" description="query point 30, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="query[30].z" valueReference="261" description="query point 30, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="query[31].x" valueReference="262" description="query point 31, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="query[31].y" valueReference="263" description="query point 31, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="query[31].z" valueReference="264" description="query point 31, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="query[32].x" valueReference="265" description="query point 32, ground-frame x (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="query[32].y" valueReference="266" description="query point 32, ground-frame y (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="query[32].z" valueReference="267" description="query point 32, ground-frame z (origin at the winch, x downstream, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="kite.x" valueReference="268" description="centre of mass, ground x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="kite.y" valueReference="269" description="centre of mass, ground y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="kite.z" valueReference="270" description="centre of mass, ground z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="kite.vx" valueReference="271" description="velocity of the centre of mass, ground x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="kite.vy" valueReference="272" description="velocity of the centre of mass, ground y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="kite.vz" valueReference="273" description="velocity of the centre of mass, ground z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="kite.roll" valueReference="274" description="roll of R = Rz(yaw) Ry(pitch) Rx(roll), body x aft / y starboard / z up; + = starboard wing up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="kite.pitch" valueReference="275" description="pitch (same sequence); + = nose up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="kite.yaw" valueReference="276" description="yaw (same sequence); 0 = nose upstream (-x ground)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="kite.quat_w" valueReference="277" description="attitude quaternion, body to ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="kite.quat_x" valueReference="278" description="attitude quaternion, body to ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="kite.quat_y" valueReference="279" description="attitude quaternion, body to ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="kite.quat_z" valueReference="280" description="attitude quaternion, body to ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="kite.p" valueReference="281" description="body angular rate about body x (aft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="kite.q" valueReference="282" description="body angular rate about body y (starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="kite.r" valueReference="283" description="body angular rate about body z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="kite.alpha" valueReference="284" description="angle of attack at the CM, atan2(v_z, v_x) of the apparent flow in body axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="kite.beta" valueReference="285" description="side-slip at the CM, asin(v_y/|v|) of the apparent flow in body axes (+ = flow towards starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="kite.speed" valueReference="286" description="speed of the CM over ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="kite.flow_speed" valueReference="287" description="flow speed at the CM (query point 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="kite.flow_u" valueReference="288" description="flow at the CM, ground x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="kite.flow_v" valueReference="289" description="flow at the CM, ground y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="kite.flow_w" valueReference="290" description="flow at the CM, ground z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="kite.elevation" valueReference="291" description="elevation of the bridle, atan2(z, sqrt(x^2+y^2))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="kite.azimuth" valueReference="292" description="azimuth of the bridle, atan2(y, x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="kite.depth" valueReference="293" description="depth of the CM below the sea surface, site.origin_depth - z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="tether.length" valueReference="294" description="unspooled tether length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="tether.tension" valueReference="295" description="tension of the link at the winch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="tether.tension_kite" valueReference="296" description="tension of the link at the kite" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="tether.strain" valueReference="297" description="largest link strain (negative = all slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="winch.speed" valueReference="298" description="actual spool speed, + = out" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="power" valueReference="299" description="mechanical power at the winch, tether.tension * winch.speed (paper eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="kite.status" valueReference="300" description="0 ok, 1 seabed reached, 2 sea surface reached, 3 tether over-strained, 4 reeled in; non-zero comes with fmi2Discard" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies="73 74 75"/>
      <Unknown index="286" dependencies="73 74 75"/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies="73 74 75"/>
      <Unknown index="289" dependencies="73"/>
      <Unknown index="290" dependencies="74"/>
      <Unknown index="291" dependencies="75"/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
