<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DualRotorCasing" guid="{afcc240d-533a-bca1-27be-4b547efa1003}" description="Rub-impact dynamics of a dual-rotor aero-engine (LP and HP Timoshenko-beam rotors on bearings) with its casing: spool speeds and disc unbalances in; node, disc, bearing and rub responses out" generationTool="DualRotorCasing build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DualRotorCasing" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1000000.0"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
      <DisplayUnit name="g.mm" factor="1000000.0"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="CasingModel">
      <Enumeration>
        <Item name="beam" value="1" description="15-element Timoshenko beam casing on two mounts"/>
        <Item name="point_mass" value="2" description="one lumped mass at the rub plane; rotor bearings to ground"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TorsionBoundary">
      <Enumeration>
        <Item name="drive_clamped" value="1" description="torsion held at each rotor&apos;s turbine disc"/>
        <Item name="free_free" value="2" description="free-free torsion with inertia relief"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: a call failed (always logged)"/>
    <Category name="logStatusWarning" description="warnings: a call succeeded with a caveat"/>
    <Category name="logStatusDiscard" description="steps refused with fmi2Discard"/>
    <Category name="logEvents" description="contact onset and release, refactorisations"/>
    <Category name="logAll" description="every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.0" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="lp.speed" valueReference="1" description="LP spool speed about +z, &gt;= 0 (the LP spin defines +z)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="10000.0" start="314.1592653589793"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="hp.speed" valueReference="2" description="HP spool speed about +z (negative: counter-rotation)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-10000.0" max="10000.0" start="-534.0707511102648"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="disc[1].unbalance" valueReference="11" description="unbalance m e of disc 1 (disc1 LP compressor)" causality="input" variability="continuous">
      <Real unit="kg.m" min="0.0" max="1.0" start="0.000156"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="disc[2].unbalance" valueReference="12" description="unbalance m e of disc 2 (disc2 LP turbine)" causality="input" variability="continuous">
      <Real unit="kg.m" min="0.0" max="1.0" start="0.000156"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="disc[3].unbalance" valueReference="13" description="unbalance m e of disc 3 (disc3 HP compressor)" causality="input" variability="continuous">
      <Real unit="kg.m" min="0.0" max="1.0" start="0.000156"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="disc[4].unbalance" valueReference="14" description="unbalance m e of disc 4 (disc4 HP turbine)" causality="input" variability="continuous">
      <Real unit="kg.m" min="0.0" max="1.0" start="0.000156"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="rub.enabled" valueReference="100" description="rub law between disc 1 and the casing on or off" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="rub.stiffness" valueReference="101" description="contact stiffness k_r" causality="parameter" variability="tunable">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="8000000.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="rub.friction" valueReference="102" description="Coulomb friction coefficient mu" causality="parameter" variability="tunable">
      <Real min="0.0" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="rub.clearance" valueReference="103" description="minimum gap c = R_c - R_d - e" causality="parameter" variability="tunable">
      <Real unit="m" displayUnit="um" min="1e-7" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="rub.casing_offset_x" valueReference="104" description="casing centre offset x_m: the bore centre sits at -(x_m, y_m) from the casing node, so the gap is smallest (c) towards +(x_m, y_m)" causality="parameter" variability="tunable">
      <Real unit="m" displayUnit="um" min="-0.01" max="0.01" start="8e-5"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="rub.casing_offset_y" valueReference="105" description="casing centre offset y_m: the bore centre sits at -(x_m, y_m) from the casing node, so the gap is smallest (c) towards +(x_m, y_m)" causality="parameter" variability="tunable">
      <Real unit="m" displayUnit="um" min="-0.01" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="rub.friction_regularisation" valueReference="106" description="velocity scale v_eps of the friction sign v / sqrt(v^2 + v_eps^2)" causality="parameter" variability="tunable">
      <Real unit="m/s" min="1e-6" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="disc[1].unbalance_phase" valueReference="301" description="phase of disc 1&apos;s unbalance relative to its spool angle" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="disc[2].unbalance_phase" valueReference="302" description="phase of disc 2&apos;s unbalance relative to its spool angle" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="disc[3].unbalance_phase" valueReference="303" description="phase of disc 3&apos;s unbalance relative to its spool angle" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="disc[4].unbalance_phase" valueReference="304" description="phase of disc 4&apos;s unbalance relative to its spool angle" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="bearing[1].kxx" valueReference="410" description="stiffness of bearing 1 (b1) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="4588000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="bearing[1].kyy" valueReference="411" description="stiffness of bearing 1 (b1) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="4588000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="bearing[1].cxx" valueReference="412" description="damping of bearing 1 (b1) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="6000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="bearing[1].cyy" valueReference="413" description="damping of bearing 1 (b1) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="6000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="bearing[2].kxx" valueReference="420" description="stiffness of bearing 2 (b2) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="2797579.626970698"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="bearing[2].kyy" valueReference="421" description="stiffness of bearing 2 (b2) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="2797579.626970698"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="bearing[2].cxx" valueReference="422" description="damping of bearing 2 (b2) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="bearing[2].cyy" valueReference="423" description="damping of bearing 2 (b2) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="bearing[3].kxx" valueReference="430" description="stiffness of bearing 3 (b3) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="54683657.485757805"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="bearing[3].kyy" valueReference="431" description="stiffness of bearing 3 (b3) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="54683657.485757805"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="bearing[3].cxx" valueReference="432" description="damping of bearing 3 (b3) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="bearing[3].cyy" valueReference="433" description="damping of bearing 3 (b3) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="bearing[4].kxx" valueReference="440" description="stiffness of bearing 4 (b4) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="3616418.729769266"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="bearing[4].kyy" valueReference="441" description="stiffness of bearing 4 (b4) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="3616418.729769266"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="bearing[4].cxx" valueReference="442" description="damping of bearing 4 (b4) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="bearing[4].cyy" valueReference="443" description="damping of bearing 4 (b4) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="bearing[5].kxx" valueReference="450" description="stiffness of bearing 5 (b5) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="230973467.5997649"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="bearing[5].kyy" valueReference="451" description="stiffness of bearing 5 (b5) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="230973467.5997649"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="bearing[5].cxx" valueReference="452" description="damping of bearing 5 (b5) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="1910.074576271189"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="bearing[5].cyy" valueReference="453" description="damping of bearing 5 (b5) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="1910.074576271189"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="bearing[6].kxx" valueReference="460" description="stiffness of bearing 6 (b6) in x" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="230973467.5997649"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="bearing[6].kyy" valueReference="461" description="stiffness of bearing 6 (b6) in y" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000.0" start="230973467.5997649"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="bearing[6].cxx" valueReference="462" description="damping of bearing 6 (b6) in x" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="1910.074576271189"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="bearing[6].cyy" valueReference="463" description="damping of bearing 6 (b6) in y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="1910.074576271189"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="damping.alpha" valueReference="200" description="Rayleigh damping alpha (C += alpha M)" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" max="1000.0" start="7.877426355269929"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="damping.beta" valueReference="201" description="Rayleigh damping beta (C += beta K)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="0.01" start="1.9003575294554668e-5"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="solver.step" valueReference="202" description="largest internal step of the implicit integrator (second order); at the default 1e-4 s the Table 2 case&apos;s steady rub statistics are within 0.81 % of a 4x finer step and its impact peaks from rest within 0.5 % of 1e-6 s (scripts/convergence.py)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="solver.hht_alpha" valueReference="203" description="HHT alpha in [-1/3, 0]; 0 = Newmark average acceleration" causality="parameter" variability="fixed">
      <Real min="-0.3333333333333333" max="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="solver.start_steady" valueReference="204" description="start from the linear steady unbalance response instead of rest" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="solver.modes" valueReference="209" description="reduced-order model: the number of fixed-interface modes of a Craig-Bampton model that keeps every disc&apos;s ux, uy, rz, the rub casing node&apos;s ux, uy and the bearings&apos; ends physical; 0 = the full model (default); more modes than the model&apos;s interior DOFs is an error; 24 reproduces the default geometry&apos;s Table 2 rub within 0.015 %" causality="parameter" variability="fixed">
      <Integer min="0" max="200" start="0"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="model.unbalance_coupling" valueReference="208" description="the unbalances turn with their discs&apos; twist and drive torsion, T_z = U (x&apos;&apos; sin psi - y&apos;&apos; cos psi); false: known loads on the rigid spool angle" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="casing.model" valueReference="205" description="casing variant" causality="parameter" variability="fixed">
      <Enumeration declaredType="CasingModel" start="1"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="torsion.boundary" valueReference="206" description="torsional boundary condition of the rotors" causality="parameter" variability="fixed">
      <Enumeration declaredType="TorsionBoundary" start="1"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="model.geometry" valueReference="207" description="geometry file: a name in the FMU&apos;s resources/ or an absolute path; shipped: default-geometry.json (paper-fit: reproduces the paper&apos;s rub study), engine-scale-geometry.json (engine-scale sections and masses, rubs only near 3000 rev/min)" causality="parameter" variability="fixed">
      <String start="default-geometry.json"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="lp.node[1].ux" valueReference="1010" description="lateral displacement x of lp node 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="lp.node[1].uy" valueReference="1011" description="lateral displacement y of lp node 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="lp.node[1].rz" valueReference="1012" description="torsional twist relative to the spool angle of lp node 1" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="lp.node[2].ux" valueReference="1020" description="lateral displacement x of lp node 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="lp.node[2].uy" valueReference="1021" description="lateral displacement y of lp node 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="lp.node[2].rz" valueReference="1022" description="torsional twist relative to the spool angle of lp node 2" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="lp.node[3].ux" valueReference="1030" description="lateral displacement x of lp node 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="lp.node[3].uy" valueReference="1031" description="lateral displacement y of lp node 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="lp.node[3].rz" valueReference="1032" description="torsional twist relative to the spool angle of lp node 3" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="lp.node[4].ux" valueReference="1040" description="lateral displacement x of lp node 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="lp.node[4].uy" valueReference="1041" description="lateral displacement y of lp node 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="lp.node[4].rz" valueReference="1042" description="torsional twist relative to the spool angle of lp node 4" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="lp.node[5].ux" valueReference="1050" description="lateral displacement x of lp node 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="lp.node[5].uy" valueReference="1051" description="lateral displacement y of lp node 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="lp.node[5].rz" valueReference="1052" description="torsional twist relative to the spool angle of lp node 5" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="lp.node[6].ux" valueReference="1060" description="lateral displacement x of lp node 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="lp.node[6].uy" valueReference="1061" description="lateral displacement y of lp node 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="lp.node[6].rz" valueReference="1062" description="torsional twist relative to the spool angle of lp node 6" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="lp.node[7].ux" valueReference="1070" description="lateral displacement x of lp node 7" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="lp.node[7].uy" valueReference="1071" description="lateral displacement y of lp node 7" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="lp.node[7].rz" valueReference="1072" description="torsional twist relative to the spool angle of lp node 7" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="lp.node[8].ux" valueReference="1080" description="lateral displacement x of lp node 8" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="lp.node[8].uy" valueReference="1081" description="lateral displacement y of lp node 8" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="lp.node[8].rz" valueReference="1082" description="torsional twist relative to the spool angle of lp node 8" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="lp.node[9].ux" valueReference="1090" description="lateral displacement x of lp node 9" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="lp.node[9].uy" valueReference="1091" description="lateral displacement y of lp node 9" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="lp.node[9].rz" valueReference="1092" description="torsional twist relative to the spool angle of lp node 9" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="lp.node[10].ux" valueReference="1100" description="lateral displacement x of lp node 10" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="lp.node[10].uy" valueReference="1101" description="lateral displacement y of lp node 10" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="lp.node[10].rz" valueReference="1102" description="torsional twist relative to the spool angle of lp node 10" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="lp.node[11].ux" valueReference="1110" description="lateral displacement x of lp node 11" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="lp.node[11].uy" valueReference="1111" description="lateral displacement y of lp node 11" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="lp.node[11].rz" valueReference="1112" description="torsional twist relative to the spool angle of lp node 11" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="lp.node[12].ux" valueReference="1120" description="lateral displacement x of lp node 12" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="lp.node[12].uy" valueReference="1121" description="lateral displacement y of lp node 12" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="lp.node[12].rz" valueReference="1122" description="torsional twist relative to the spool angle of lp node 12" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="lp.node[13].ux" valueReference="1130" description="lateral displacement x of lp node 13" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="lp.node[13].uy" valueReference="1131" description="lateral displacement y of lp node 13" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="lp.node[13].rz" valueReference="1132" description="torsional twist relative to the spool angle of lp node 13" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="lp.node[14].ux" valueReference="1140" description="lateral displacement x of lp node 14" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="lp.node[14].uy" valueReference="1141" description="lateral displacement y of lp node 14" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="lp.node[14].rz" valueReference="1142" description="torsional twist relative to the spool angle of lp node 14" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="hp.node[1].ux" valueReference="2010" description="lateral displacement x of hp node 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="hp.node[1].uy" valueReference="2011" description="lateral displacement y of hp node 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="hp.node[1].rz" valueReference="2012" description="torsional twist relative to the spool angle of hp node 1" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="hp.node[2].ux" valueReference="2020" description="lateral displacement x of hp node 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="hp.node[2].uy" valueReference="2021" description="lateral displacement y of hp node 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="hp.node[2].rz" valueReference="2022" description="torsional twist relative to the spool angle of hp node 2" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="hp.node[3].ux" valueReference="2030" description="lateral displacement x of hp node 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="hp.node[3].uy" valueReference="2031" description="lateral displacement y of hp node 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="hp.node[3].rz" valueReference="2032" description="torsional twist relative to the spool angle of hp node 3" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="hp.node[4].ux" valueReference="2040" description="lateral displacement x of hp node 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="hp.node[4].uy" valueReference="2041" description="lateral displacement y of hp node 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="hp.node[4].rz" valueReference="2042" description="torsional twist relative to the spool angle of hp node 4" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="hp.node[5].ux" valueReference="2050" description="lateral displacement x of hp node 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="hp.node[5].uy" valueReference="2051" description="lateral displacement y of hp node 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="hp.node[5].rz" valueReference="2052" description="torsional twist relative to the spool angle of hp node 5" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="hp.node[6].ux" valueReference="2060" description="lateral displacement x of hp node 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="hp.node[6].uy" valueReference="2061" description="lateral displacement y of hp node 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="hp.node[6].rz" valueReference="2062" description="torsional twist relative to the spool angle of hp node 6" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="hp.node[7].ux" valueReference="2070" description="lateral displacement x of hp node 7" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="hp.node[7].uy" valueReference="2071" description="lateral displacement y of hp node 7" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="hp.node[7].rz" valueReference="2072" description="torsional twist relative to the spool angle of hp node 7" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="casing.node[1].ux" valueReference="3010" description="casing node 1 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="casing.node[1].uy" valueReference="3011" description="casing node 1 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="casing.node[1].ax" valueReference="3013" description="casing node 1 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="casing.node[1].ay" valueReference="3014" description="casing node 1 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="casing.node[2].ux" valueReference="3020" description="casing node 2 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="casing.node[2].uy" valueReference="3021" description="casing node 2 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="casing.node[2].ax" valueReference="3023" description="casing node 2 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="casing.node[2].ay" valueReference="3024" description="casing node 2 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="casing.node[3].ux" valueReference="3030" description="casing node 3 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="casing.node[3].uy" valueReference="3031" description="casing node 3 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="casing.node[3].ax" valueReference="3033" description="casing node 3 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="casing.node[3].ay" valueReference="3034" description="casing node 3 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="casing.node[4].ux" valueReference="3040" description="casing node 4 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="casing.node[4].uy" valueReference="3041" description="casing node 4 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="casing.node[4].ax" valueReference="3043" description="casing node 4 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="casing.node[4].ay" valueReference="3044" description="casing node 4 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="casing.node[5].ux" valueReference="3050" description="casing node 5 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="casing.node[5].uy" valueReference="3051" description="casing node 5 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="casing.node[5].ax" valueReference="3053" description="casing node 5 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="casing.node[5].ay" valueReference="3054" description="casing node 5 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="casing.node[6].ux" valueReference="3060" description="casing node 6 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="casing.node[6].uy" valueReference="3061" description="casing node 6 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="casing.node[6].ax" valueReference="3063" description="casing node 6 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 138 -->
    <ScalarVariable name="casing.node[6].ay" valueReference="3064" description="casing node 6 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 139 -->
    <ScalarVariable name="casing.node[7].ux" valueReference="3070" description="casing node 7 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 140 -->
    <ScalarVariable name="casing.node[7].uy" valueReference="3071" description="casing node 7 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 141 -->
    <ScalarVariable name="casing.node[7].ax" valueReference="3073" description="casing node 7 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 142 -->
    <ScalarVariable name="casing.node[7].ay" valueReference="3074" description="casing node 7 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 143 -->
    <ScalarVariable name="casing.node[8].ux" valueReference="3080" description="casing node 8 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 144 -->
    <ScalarVariable name="casing.node[8].uy" valueReference="3081" description="casing node 8 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 145 -->
    <ScalarVariable name="casing.node[8].ax" valueReference="3083" description="casing node 8 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 146 -->
    <ScalarVariable name="casing.node[8].ay" valueReference="3084" description="casing node 8 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 147 -->
    <ScalarVariable name="casing.node[9].ux" valueReference="3090" description="casing node 9 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 148 -->
    <ScalarVariable name="casing.node[9].uy" valueReference="3091" description="casing node 9 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 149 -->
    <ScalarVariable name="casing.node[9].ax" valueReference="3093" description="casing node 9 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 150 -->
    <ScalarVariable name="casing.node[9].ay" valueReference="3094" description="casing node 9 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 151 -->
    <ScalarVariable name="casing.node[10].ux" valueReference="3100" description="casing node 10 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 152 -->
    <ScalarVariable name="casing.node[10].uy" valueReference="3101" description="casing node 10 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 153 -->
    <ScalarVariable name="casing.node[10].ax" valueReference="3103" description="casing node 10 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 154 -->
    <ScalarVariable name="casing.node[10].ay" valueReference="3104" description="casing node 10 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 155 -->
    <ScalarVariable name="casing.node[11].ux" valueReference="3110" description="casing node 11 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 156 -->
    <ScalarVariable name="casing.node[11].uy" valueReference="3111" description="casing node 11 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 157 -->
    <ScalarVariable name="casing.node[11].ax" valueReference="3113" description="casing node 11 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 158 -->
    <ScalarVariable name="casing.node[11].ay" valueReference="3114" description="casing node 11 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 159 -->
    <ScalarVariable name="casing.node[12].ux" valueReference="3120" description="casing node 12 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 160 -->
    <ScalarVariable name="casing.node[12].uy" valueReference="3121" description="casing node 12 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 161 -->
    <ScalarVariable name="casing.node[12].ax" valueReference="3123" description="casing node 12 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 162 -->
    <ScalarVariable name="casing.node[12].ay" valueReference="3124" description="casing node 12 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 163 -->
    <ScalarVariable name="casing.node[13].ux" valueReference="3130" description="casing node 13 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 164 -->
    <ScalarVariable name="casing.node[13].uy" valueReference="3131" description="casing node 13 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 165 -->
    <ScalarVariable name="casing.node[13].ax" valueReference="3133" description="casing node 13 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 166 -->
    <ScalarVariable name="casing.node[13].ay" valueReference="3134" description="casing node 13 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 167 -->
    <ScalarVariable name="casing.node[14].ux" valueReference="3140" description="casing node 14 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 168 -->
    <ScalarVariable name="casing.node[14].uy" valueReference="3141" description="casing node 14 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 169 -->
    <ScalarVariable name="casing.node[14].ax" valueReference="3143" description="casing node 14 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 170 -->
    <ScalarVariable name="casing.node[14].ay" valueReference="3144" description="casing node 14 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 171 -->
    <ScalarVariable name="casing.node[15].ux" valueReference="3150" description="casing node 15 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 172 -->
    <ScalarVariable name="casing.node[15].uy" valueReference="3151" description="casing node 15 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 173 -->
    <ScalarVariable name="casing.node[15].ax" valueReference="3153" description="casing node 15 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 174 -->
    <ScalarVariable name="casing.node[15].ay" valueReference="3154" description="casing node 15 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 175 -->
    <ScalarVariable name="casing.node[16].ux" valueReference="3160" description="casing node 16 displacement x" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 176 -->
    <ScalarVariable name="casing.node[16].uy" valueReference="3161" description="casing node 16 displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 177 -->
    <ScalarVariable name="casing.node[16].ax" valueReference="3163" description="casing node 16 acceleration x" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 178 -->
    <ScalarVariable name="casing.node[16].ay" valueReference="3164" description="casing node 16 acceleration y" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- Index 179 -->
    <ScalarVariable name="disc[1].ux" valueReference="4010" description="disc 1 ux" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 180 -->
    <ScalarVariable name="disc[1].uy" valueReference="4011" description="disc 1 uy" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 181 -->
    <ScalarVariable name="disc[1].rz" valueReference="4012" description="disc 1 rz" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 182 -->
    <ScalarVariable name="disc[1].unbalance_torque" valueReference="4015" description="unbalance torque on disc 1 about +z, T_z = U x&apos;&apos; sin psi - U y&apos;&apos; cos psi; 0 without model.unbalance_coupling" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 183 -->
    <ScalarVariable name="disc[2].ux" valueReference="4020" description="disc 2 ux" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 184 -->
    <ScalarVariable name="disc[2].uy" valueReference="4021" description="disc 2 uy" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 185 -->
    <ScalarVariable name="disc[2].rz" valueReference="4022" description="disc 2 rz" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 186 -->
    <ScalarVariable name="disc[2].unbalance_torque" valueReference="4025" description="unbalance torque on disc 2 about +z, T_z = U x&apos;&apos; sin psi - U y&apos;&apos; cos psi; 0 without model.unbalance_coupling" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 187 -->
    <ScalarVariable name="disc[3].ux" valueReference="4030" description="disc 3 ux" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 188 -->
    <ScalarVariable name="disc[3].uy" valueReference="4031" description="disc 3 uy" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 189 -->
    <ScalarVariable name="disc[3].rz" valueReference="4032" description="disc 3 rz" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 190 -->
    <ScalarVariable name="disc[3].unbalance_torque" valueReference="4035" description="unbalance torque on disc 3 about +z, T_z = U x&apos;&apos; sin psi - U y&apos;&apos; cos psi; 0 without model.unbalance_coupling" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 191 -->
    <ScalarVariable name="disc[4].ux" valueReference="4040" description="disc 4 ux" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 192 -->
    <ScalarVariable name="disc[4].uy" valueReference="4041" description="disc 4 uy" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 193 -->
    <ScalarVariable name="disc[4].rz" valueReference="4042" description="disc 4 rz" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 194 -->
    <ScalarVariable name="disc[4].unbalance_torque" valueReference="4045" description="unbalance torque on disc 4 about +z, T_z = U x&apos;&apos; sin psi - U y&apos;&apos; cos psi; 0 without model.unbalance_coupling" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 195 -->
    <ScalarVariable name="rub.penetration" valueReference="5000" description="penetration delta = xi - e - c (0 out of contact)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 196 -->
    <ScalarVariable name="rub.normal_force" valueReference="5001" description="normal rub force F_N = k_r delta" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 197 -->
    <ScalarVariable name="rub.friction_force" valueReference="5002" description="friction force F_T = mu F_N s(v_s), signed like the sliding velocity" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 198 -->
    <ScalarVariable name="rub.disc_fx" valueReference="5003" description="rub force on disc 1, x" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 199 -->
    <ScalarVariable name="rub.disc_fy" valueReference="5004" description="rub force on disc 1, y" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 200 -->
    <ScalarVariable name="rub.contact" valueReference="5005" description="disc 1 touches the casing" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 201 -->
    <ScalarVariable name="rub.sliding_velocity" valueReference="5006" description="sliding velocity of the disc rim on the casing" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 202 -->
    <ScalarVariable name="bearing[1].fx" valueReference="6010" description="load carried by bearing 1, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 203 -->
    <ScalarVariable name="bearing[1].fy" valueReference="6011" description="load carried by bearing 1, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 204 -->
    <ScalarVariable name="bearing[2].fx" valueReference="6020" description="load carried by bearing 2, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 205 -->
    <ScalarVariable name="bearing[2].fy" valueReference="6021" description="load carried by bearing 2, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 206 -->
    <ScalarVariable name="bearing[3].fx" valueReference="6030" description="load carried by bearing 3, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 207 -->
    <ScalarVariable name="bearing[3].fy" valueReference="6031" description="load carried by bearing 3, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 208 -->
    <ScalarVariable name="bearing[4].fx" valueReference="6040" description="load carried by bearing 4, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 209 -->
    <ScalarVariable name="bearing[4].fy" valueReference="6041" description="load carried by bearing 4, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 210 -->
    <ScalarVariable name="bearing[5].fx" valueReference="6050" description="load carried by bearing 5, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 211 -->
    <ScalarVariable name="bearing[5].fy" valueReference="6051" description="load carried by bearing 5, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 212 -->
    <ScalarVariable name="bearing[6].fx" valueReference="6060" description="load carried by bearing 6, x: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 213 -->
    <ScalarVariable name="bearing[6].fy" valueReference="6061" description="load carried by bearing 6, y: K (u_a - u_b) + C (v_a - v_b)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 214 -->
    <ScalarVariable name="lp.rub_torque" valueReference="5100" description="rub torque about +z on the lp rotor (negative opposes positive spin)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 215 -->
    <ScalarVariable name="hp.rub_torque" valueReference="5101" description="rub torque about +z on the hp rotor (negative opposes positive spin)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 216 -->
    <ScalarVariable name="lp.drive_torque" valueReference="5110" description="reaction torque of the lp drive clamp about +z (0 for free-free torsion)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 217 -->
    <ScalarVariable name="hp.drive_torque" valueReference="5111" description="reaction torque of the hp drive clamp about +z (0 for free-free torsion)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 218 -->
    <ScalarVariable name="lp.angle" valueReference="5120" description="lp spool angle, the integral of its speed" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- Index 219 -->
    <ScalarVariable name="hp.angle" valueReference="5121" description="hp spool angle, the integral of its speed" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- Index 220 -->
    <ScalarVariable name="model.vibration_energy" valueReference="5200" description="kinetic plus strain energy of the vibration, v^T M v / 2 + u^T K u / 2" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 221 -->
    <ScalarVariable name="model.damping_power" valueReference="5201" description="power dissipated by all damping, v^T C v" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
