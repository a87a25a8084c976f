<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>main</name>
    <message>
        <source>Torsional-vibration workbench for viscous dampers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the versions of TorsionBench and its libraries.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render every figure into DIR and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign or run to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the campaign report (PDF) to FILE and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign file to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the demo campaign.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure formats, comma separated (png,svg,pdf).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG resolution.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure size: single (90 mm) or double (190 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Display units of the exported figures: angle,speed,frequency, e.g. deg,Hz,cpm (rad|mrad|deg, r/min|Hz, Hz|cpm).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app</name>
    <message>
        <source>Campaigns and runs (*.json %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All run files (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set inertia of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set absolute damping of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set stiffness of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set relative damping of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set damper ring inertia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set damper stiffness k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set damper damping c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TorsionBench campaign report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 in the campaign, %2 analysed, %3 identified</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>orders %1; blocks of %2 revolutions, overlap %3, %4 window; points near the natural frequency: %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within %1 Hz of each order&apos;s peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the half-power points of each order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 stations%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, viscous damper at station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-run figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none (no analysed run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TorsionBench %1; Qt %2, Qwt %3, Eigen %4, FFTW %5, matio %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Item</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assumptions of the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Identified dynamic spring constant k and damping c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per run and order: the inverse-variance weighted mean of the points near the order&apos;s natural frequency that are not ill-conditioned (tape-limited integer orders only when no other point qualifies), with its 1-sigma standard error.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not analysed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no qualifying point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tape-limited only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ill-conditioned left out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring %1 (series %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ν [m²/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k [N m/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c [N m s/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no note)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conditioning notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the %1 identified points is ill-conditioned.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of the %2 identified points are flagged ill-conditioned and left out of the tables above. The reasons, each with the number of points and one example:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reason (example)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid-law fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One Maxwell law per fluid, k = K_g G&apos;(ω), c = K_g μ&apos;(ω), fitted to the well-conditioned points of every ring with that fluid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not fitted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 points, reduced χ² %2; G = %3 Pa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T [K]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ [Pa s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>λ [ms]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One plateau modulus for every fluid: G = %1 Pa (chi-square %2 with %3 degrees of freedom, p = %4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign report: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1: %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1: %2 of run %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaft-line model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1: mode shapes (the inertia ring as its own degree of freedom on the fluid&apos;s k(f)) and receptance at the pulley</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SYNTHETIC DATA - </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>page %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::BrowserDock</name>
    <message>
        <source>Peripheral-gap series (P)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lateral-gap series (L)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard damper (S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ν [m²/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k [N m/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c [N m s/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid %1 (%2 m²/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>analysed (%1 points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>excluded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::Commands</name>
    <message>
        <source>Include %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exclude %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit notes of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set viscosity of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set ring inertia of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add run %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the rings of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add figure %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply damper design %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the fitted fluid laws</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::ComparisonTab</name>
    <message>
        <source>Order:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station of the shaft-line model (or the inertia ring) whose computed amplitude is shown; the run is measured at the damper casing (casing channel) and the ring (ring channel)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaft loads:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vibratory torque</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal shear stress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (measured: casing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inertia ring (measured: ring)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a run in the browser: its tracked orders are compared here.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::CoreAdapters</name>
    <message>
        <source>order %1 peak (model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>synthesised over orders %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model has no engine data: no excitation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak shear stress [MPa]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak casing amplitude [mrad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak heat load [W/m^2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak receptance [rad/(N m)]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring mass [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring inertia [kg m^2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>feasible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 designs, %2 feasible, %3 on the Pareto front; heat-load limit %4 W/m^2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::DesignPanel</name>
    <message>
        <source>Peak shear stress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak casing amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak heat load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fluid law of the designs: a law fitted to the campaign (Analysis &gt; fit), or the model&apos;s own fluid model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every catalogue fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also try each fluid of the catalogue: its fitted law, or the chosen law scaled to its viscosity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> W/m^2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damper heat load per wetted area above which a design is infeasible. The default is an assumption (README, &quot;Damper design search&quot;): use the damper maker&apos;s figure.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Objective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heat limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>To</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tick the quantities to vary, set their ranges and press Search.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double-click a design to apply it to the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The search failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The search was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s fluid (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, fitted at %2 K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None: constant k, c only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not searched: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Searching ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>. Best: %1, %2 %3 (the model&apos;s damper: %4). Click a design to apply it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>. No feasible design.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>. No feasible design: %1 of them: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The document is read-only: the design was not applied.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design %1 is not feasible (%2): not applied.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied design %1 (%2) to the model; Edit &gt; Undo restores the damper.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::DisplayUnitChoices</name>
    <message>
        <source>Angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angles in:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit of torsional displacements and amplitudes (phases and crank angles stay in degrees)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mrad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speeds in:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit of engine speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r/min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hz (rev/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequencies</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequencies in:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit of frequencies (natural frequencies, spectra, k(f))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cycles/min (cpm)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::DocumentSession</name>
    <message>
        <source>Loading %1 cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1 cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has unsaved changes autosaved on %2 (TorsionBench was not closed normally). Restore them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot restore the autosave %1: %2. The saved file is opened instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosaved changes of %1 discarded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes of %1 restored from its autosave; save to keep them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is being edited by another running TorsionBench (%2). It is opened read-only: edits are disabled and nothing is autosaved. Use &quot;Save campaign as&quot; to keep a copy under another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The folder of %1 is not writable (%2). The campaign is opened read-only: edits are disabled and nothing is autosaved. Use &quot;Save campaign as&quot; to keep a copy elsewhere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign opened read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 MiB)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Large file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Files larger than %1 MiB (%2 MiB in all):
%3

Loading them can take long and use much memory. Load anyway?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes autosaved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The campaign &quot;%1&quot; has unsaved changes. Save them before closing it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes of %1 discarded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo campaign is regenerated data and may be replaced when TorsionBench is updated. Save your changes under another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save to %1: it is being edited by another running TorsionBench (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import of %1 cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot add the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The campaign is read-only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added %1 to the campaign (imported with the %2 reader)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::ImportDialog</name>
    <message>
        <source>Casing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tacho</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angular displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angular speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulse edge times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulse counter ticks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tacho square wave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kinematic viscosity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid density</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring inertia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steady speed [rpm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The remembered profile could not be read (%1); using the suggestion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-filled with the profile last used for %1 files (&quot;%2&quot;); the suggestion&apos;s notes follow.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The profile last used for %1 files does not fit this file (a channel it maps is missing); the suggestion is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preview failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported with warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was imported with these warnings:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value [file units]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels in the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preview of the selected channels (file units)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channel mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run metadata</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File metadata</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Load profile...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save profile...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load import profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import profiles (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save import profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import profiles (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulses per rev</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counter clock [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time stamps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Periods</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time base</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file&apos;s own (per channel)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A time channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start and interval given here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time channel:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its unit:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start [s]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval [s]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Format: %2 (reader &quot;%3&quot;), channels: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(not mapped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The suggestion is incomplete: map at least the casing and the ring with their units.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reader: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (not in this file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 counter clock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time base start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time base interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The profile %1 was written for the reader &quot;%2&quot;; this file is read by &quot;%3&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile loaded from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the channels for the preview...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select channels in the table to preview them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add to campaign &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::LogDock</name>
    <message>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>info</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::MainWindow</name>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the running analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo campaign ready: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot create the demo campaign: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo generation cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysing %p %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>analysed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign analysed: %1 runs in %2 s, %3 failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign analysis failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campaign analysis cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open campaign or run...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open campaign or run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;demo campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save campaign &amp;as...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export figure...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export figure &amp;data (CSV)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;all figures...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Analyse campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Esc</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes when TorsionBench is restarted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure &amp;size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Single column (90 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double column (190 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure &amp;resolution...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG resolution [dpi]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About TorsionBench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About TorsionBench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;TorsionBench %1&lt;/b&gt;&lt;p&gt;Torsional-vibration workbench for viscous crankshaft dampers measured by the two-point method.&lt;/p&gt;&lt;p&gt;The demo campaign is synthetic data generated from the paper&apos;s test matrix (Kodama &amp;amp; Honda 2018).&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (synthetic demo data)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing the demo campaign...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening the demo campaign in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Generating demo %1/%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1 (%2 runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model lines in the Campbell diagram: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a campaign to analyse it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export figure data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export all figures to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1 figures to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure copied to the clipboard (image and CSV data)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Autosave interval...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosave edited campaigns every [s] (0 = off):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask before loading &amp;large files...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Large files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask before loading files larger than [MiB] (0 = never):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (read-only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1%2%3[*] - TorsionBench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import measurement...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import measurement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Use fitted fluid laws in the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figs. 3-4 then compute the casing amplitude from the fitted k(f), c(f) of each run&apos;s fluid instead of one constant pair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analyse the campaign first (Analysis &gt; Analyse campaign): the report shows its results.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export campaign report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report of %1 pages written to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 runs overlaid in %2 ms (drawing on the GUI thread: %3 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overlay: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::ModelDock</name>
    <message>
        <source>Shaft-line model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modes and FRF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaft loads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No shaft loads: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vibratory torque [N m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal shear stress [MPa]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The document is read-only: the model was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model cannot be shown: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::PlotArea</name>
    <message>
        <source>x-axis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crank angle [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waveform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orders:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Major orders (3, 4.5, 6, 7.5, 9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orders 4.5-9 (first mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All orders</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order tracks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campbell diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order map, casing: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Campbell diagram, casing: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the rings this figure shows (saved with the campaign)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings: all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid-law fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residuals of the fitted fluid laws: (observed - fitted) / stated error of k and c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double-click: harmonic cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lines at the multiples of the order double-clicked and their amplitudes; Esc clears them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double-click cuts:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the order → Order tracks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the speed → Order spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A double-click on the map cuts the order there (amplitude and phase vs speed) into Order tracks, or the order spectrum of the analysis block at that speed into Order spectrum. A click sets the speed cursor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>order map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cut: order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1 cut from the %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to cut there: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (cut from the %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 runs, each at its peak speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 runs overlaid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured vs computed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::PropertiesDock</name>
    <message>
        <source>Run properties</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Included in the campaign analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from the fluid catalogue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from the run file / ring catalogue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Series:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Viscosity ν [m²/s]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring inertia I [kg m²]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Identified:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k = %1 N m/rad
c = %2 N m s/rad
fit RMS %3 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::SettingsDock</name>
    <message>
        <source>Analysis settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine orders identified per block, e.g. 4.5, 6, 7.5, 9</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> rev</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Logarithmic colour scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analyse campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orders:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Block length:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Block overlap:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band around f₁:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::SourceChannelModel</name>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angular displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angular speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pulse edge times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pulse counter ticks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tacho square wave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vs %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>own abscissa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dt [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity (guess)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::app::UnitsMenu</name>
    <message>
        <source>&amp;Units</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::AmplitudeCurveView</name>
    <message>
        <source>order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all orders</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, %1 m²/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>peripheral-gap series</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lateral-gap series</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all rings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 m²/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 (markers measured, lines computed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 computed ±%2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Casing amplitude [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DesignTableModel</name>
    <message>
        <source>Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak heat load [W/m^2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DesignView</name>
    <message>
        <source>Damper designs: Pareto front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Objective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Infeasible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feasible designs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model&apos;s damper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>design %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fluid %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (click to apply)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DynamicCharacteristicsView</name>
    <message>
        <source>Kinematic viscosity [m²/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torsional stiffness k [N m/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torsional damping c [N m s/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ±1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ill-conditioned ±1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;Ill-conditioned:&lt;/b&gt; %1&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;Ill-conditioned&lt;/b&gt;&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;i&gt;Integer order: carries the tapes&apos; stripe-width error, which is not in the stated uncertainty.&lt;/i&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ill-conditioned: k, c not resolved, not used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Newtonian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitted fluid law</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Newtonian c = K_g ρ ν (nominal ν)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; (series %2), ν = %3 m²/s&lt;br&gt;order %4, f = %5, N = %6&lt;br&gt;k = %7 ± %8 N m/rad&lt;br&gt;c = %9 ± %10 N m s/rad</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::FitResidualView</name>
    <message>
        <source>(observed - fitted) / stated error [-]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::MeasuredComputedView</name>
    <message>
        <source>Engine speed [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured vs computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, order %2 at %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>markers: measured (%1) ±1σ; line: computed with %2, bands ±1σ and ±2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured at %1: computed with %2 only, bands ±1σ and ±2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed ±%1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured ±1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual: RMS %1 %2 (%3 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bars: ±1σ of measured and computed together; the percentage is the RMS residual relative to the RMS measured amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual ±1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ModelView</name>
    <message>
        <source>Mode shapes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative amplitude [-]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Receptance at the pulley</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley receptance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode %1: damper ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>damper ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|Θ/T| [%1/(N m)]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode %1: %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderMapView</name>
    <message>
        <source>Engine order [-]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frequency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode %1: %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f%1 = %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed %1 %2, %3 %4, amplitude %5 %6</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderSpectrumView</name>
    <message>
        <source>Engine order [-]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Casing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Casing phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Harmonic cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Harmonic cursor: fundamental order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
%1× (order %2): casing %3, ring %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 casing, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ring, %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderTrackView</name>
    <message>
        <source>Order %1 ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>solid with markers: casing, dashed: ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1 phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1 ring phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 casing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order %1 of %2 runs overlaid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the overlaid runs has a track of the chosen orders</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::PlotView</name>
    <message>
        <source>Cursor A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cursor B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A: %1, %2
B: %3, %4
Δx = %5, Δy = %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
1/Δx = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
Δx = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
B/A = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed cursor</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ShaftLoadView</name>
    <message>
        <source>Vibratory torque [N m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal shear stress [MPa]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaft vibratory torque</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaft nominal shear stress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No shaft of the model has a diameter: no nominal shear stress.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ShaftModelTableModel</name>
    <message>
        <source>Damper ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inertia [kg m²]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Absolute damping [N m s/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stiffness to next [N m/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative damping to next [N m s/rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damper between ring and casing: the complex spring k + jωc (constants)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damper between ring and casing: the complex spring k + jωc of the fluid law, shown at %1 %2 (first natural frequency with the ring locked). Editing k or c replaces the frequency-dependent law by these constants; Undo restores it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>torsion::widgets::WaveformView</name>
    <message>
        <source>Casing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inertia ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crank angle [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Casing (cycle mean removed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inertia ring (cycle mean removed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ casing [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ ring [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>widgets</name>
    <message>
        <source>Choose a run in the browser.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analyse the campaign (Analysis &gt; Analyse campaign) first: the computed curve uses this run&apos;s identified k, c.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This run has no well-conditioned k, c near a natural frequency and its fluid has no law: there is no damper to compute with.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The shaft-line model has no engine data or no damper: nothing to compute.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inertia ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the fluid law of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k = %1 N m/rad, c = %2 N m s/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>order %1 alone, with this run&apos;s damper</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
