<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>main</name>
    <message>
        <source>Torsional-vibration workbench for viscous dampers</source>
        <translation>粘性ダンパのためのねじり振動ワークベンチ</translation>
    </message>
    <message>
        <source>Print the versions of TorsionBench and its libraries.</source>
        <translation>TorsionBench と使用ライブラリのバージョンを表示します。</translation>
    </message>
    <message>
        <source>Render every figure into DIR and exit.</source>
        <translation>すべての図を DIR に出力して終了します。</translation>
    </message>
    <message>
        <source>Campaign or run to open.</source>
        <translation>開くキャンペーンまたは計測ラン。</translation>
    </message>
    <message>
        <source>Write the campaign report (PDF) to FILE and exit.</source>
        <translation>キャンペーンレポート（PDF）を FILE に書き出して終了します。</translation>
    </message>
    <message>
        <source>Campaign file to open.</source>
        <translation>開くキャンペーンファイル。</translation>
    </message>
    <message>
        <source>Use the demo campaign.</source>
        <translation>デモキャンペーンを使用します。</translation>
    </message>
    <message>
        <source>Figure formats, comma separated (png,svg,pdf).</source>
        <translation>図の形式（カンマ区切り: png,svg,pdf）。</translation>
    </message>
    <message>
        <source>PNG resolution.</source>
        <translation>PNG の解像度。</translation>
    </message>
    <message>
        <source>Figure size: single (90 mm) or double (190 mm).</source>
        <translation>図の大きさ: single（90 mm）または double（190 mm）。</translation>
    </message>
    <message>
        <source>Display units of the exported figures: angle,speed,frequency, e.g. deg,Hz,cpm (rad|mrad|deg, r/min|Hz, Hz|cpm).</source>
        <translation>出力する図の表示単位: 角度,回転速度,周波数（例: deg,Hz,cpm。rad|mrad|deg、r/min|Hz、Hz|cpm）。</translation>
    </message>
</context>
<context>
    <name>torsion::app</name>
    <message>
        <source>Campaigns and runs (*.json %1)</source>
        <translation>キャンペーンと計測ラン (*.json %1)</translation>
    </message>
    <message>
        <source>Campaign files (*.json)</source>
        <translation>キャンペーンファイル (*.json)</translation>
    </message>
    <message>
        <source>All run files (%1)</source>
        <translation>すべての計測ファイル (%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Set inertia of %1</source>
        <translation>%1 の慣性モーメントを設定</translation>
    </message>
    <message>
        <source>Set absolute damping of %1</source>
        <translation>%1 の絶対減衰を設定</translation>
    </message>
    <message>
        <source>Set stiffness of %1</source>
        <translation>%1 の剛性を設定</translation>
    </message>
    <message>
        <source>Set relative damping of %1</source>
        <translation>%1 の相対減衰を設定</translation>
    </message>
    <message>
        <source>Set damper ring inertia</source>
        <translation>ダンパリングの慣性モーメントを設定</translation>
    </message>
    <message>
        <source>Set damper stiffness k</source>
        <translation>ダンパ剛性 k を設定</translation>
    </message>
    <message>
        <source>Set damper damping c</source>
        <translation>ダンパ減衰 c を設定</translation>
    </message>
    <message>
        <source>TorsionBench campaign report</source>
        <translation>TorsionBench キャンペーンレポート</translation>
    </message>
    <message>
        <source>Campaign file</source>
        <translation>キャンペーンファイル</translation>
    </message>
    <message>
        <source>Report written</source>
        <translation>作成日時</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>計測ラン</translation>
    </message>
    <message>
        <source>%1 in the campaign, %2 analysed, %3 identified</source>
        <translation>キャンペーン内 %1、解析済み %2、同定済み %3</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>解析</translation>
    </message>
    <message>
        <source>orders %1; blocks of %2 revolutions, overlap %3, %4 window; points near the natural frequency: %5</source>
        <translation>次数 %1、ブロック長 %2 回転、オーバーラップ %3、%4 窓、固有振動数近傍の点: %5</translation>
    </message>
    <message>
        <source>within %1 Hz of each order&apos;s peak</source>
        <translation>各次数のピークから %1 Hz 以内</translation>
    </message>
    <message>
        <source>the half-power points of each order</source>
        <translation>各次数の半値幅の範囲</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>モデル</translation>
    </message>
    <message>
        <source>%1: %2 stations%3</source>
        <translation>%1: %2 ステーション%3</translation>
    </message>
    <message>
        <source>, viscous damper at station %1</source>
        <translation>、粘性ダンパはステーション %1</translation>
    </message>
    <message>
        <source>Per-run figures</source>
        <translation>ラン別の図</translation>
    </message>
    <message>
        <source>none (no analysed run)</source>
        <translation>なし（解析済みのランがありません）</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>ソフトウェア</translation>
    </message>
    <message>
        <source>TorsionBench %1; Qt %2, Qwt %3, Eigen %4, FFTW %5, matio %6</source>
        <translation>TorsionBench %1、Qt %2、Qwt %3、Eigen %4、FFTW %5、matio %6</translation>
    </message>
    <message>
        <source>Item</source>
        <translation>項目</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <source>Assumptions of the model</source>
        <translation>モデルの仮定</translation>
    </message>
    <message>
        <source>Identified dynamic spring constant k and damping c</source>
        <translation>同定された動的ばね定数 k と減衰係数 c</translation>
    </message>
    <message>
        <source>Per run and order: the inverse-variance weighted mean of the points near the order&apos;s natural frequency that are not ill-conditioned (tape-limited integer orders only when no other point qualifies), with its 1-sigma standard error.</source>
        <translation>ランと次数ごとに、固有振動数近傍で悪条件でない点の逆分散加重平均と、その 1σ 標準誤差（テープ精度で制限される整数次は、ほかに該当する点がない場合のみ）。</translation>
    </message>
    <message>
        <source>not analysed: %1</source>
        <translation>未解析: %1</translation>
    </message>
    <message>
        <source>no qualifying point</source>
        <translation>該当する点なし</translation>
    </message>
    <message>
        <source>tape-limited only</source>
        <translation>テープ精度で制限される点のみ</translation>
    </message>
    <message>
        <source>%1 ill-conditioned left out</source>
        <translation>悪条件の %1 点を除外</translation>
    </message>
    <message>
        <source>Ring %1 (series %2)</source>
        <translation>リング %1（シリーズ %2）</translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation>封入油</translation>
    </message>
    <message>
        <source>ν [m²/s]</source>
        <translation>ν [m²/s]</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>次数</translation>
    </message>
    <message>
        <source>k [N m/rad]</source>
        <translation>k [N m/rad]</translation>
    </message>
    <message>
        <source>c [N m s/rad]</source>
        <translation>c [N m s/rad]</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>備考</translation>
    </message>
    <message>
        <source>(no note)</source>
        <translation>（説明なし）</translation>
    </message>
    <message>
        <source>Conditioning notes</source>
        <translation>悪条件の説明</translation>
    </message>
    <message>
        <source>None of the %1 identified points is ill-conditioned.</source>
        <translation>同定した %1 点に悪条件の点はありません。</translation>
    </message>
    <message>
        <source>%1 of the %2 identified points are flagged ill-conditioned and left out of the tables above. The reasons, each with the number of points and one example:</source>
        <translation>同定した %2 点のうち %1 点は悪条件と判定され、上の表から除外されています。理由ごとの点数と例:</translation>
    </message>
    <message>
        <source>Reason (example)</source>
        <translation>理由（例）</translation>
    </message>
    <message>
        <source>Fluid-law fit</source>
        <translation>流体則の当てはめ</translation>
    </message>
    <message>
        <source>One Maxwell law per fluid, k = K_g G&apos;(ω), c = K_g μ&apos;(ω), fitted to the well-conditioned points of every ring with that fluid.</source>
        <translation>流体ごとに一つの Maxwell 則 k = K_g G&apos;(ω)、c = K_g μ&apos;(ω) を、その流体を用いた全リングの良条件の点に当てはめたもの。</translation>
    </message>
    <message>
        <source>not fitted: %1</source>
        <translation>当てはめなし: %1</translation>
    </message>
    <message>
        <source>%1 points, reduced χ² %2; G = %3 Pa</source>
        <translation>%1 点、換算 χ² %2、G = %3 Pa</translation>
    </message>
    <message>
        <source>T [K]</source>
        <translation>T [K]</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>モード</translation>
    </message>
    <message>
        <source>μ [Pa s]</source>
        <translation>μ [Pa s]</translation>
    </message>
    <message>
        <source>λ [ms]</source>
        <translation>λ [ms]</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>当てはめ</translation>
    </message>
    <message>
        <source>One plateau modulus for every fluid: G = %1 Pa (chi-square %2 with %3 degrees of freedom, p = %4).</source>
        <translation>全流体に共通の平坦弾性率: G = %1 Pa（カイ二乗 %2、自由度 %3、p = %4）。</translation>
    </message>
    <message>
        <source>Campaign report: %1</source>
        <translation>キャンペーンレポート: %1</translation>
    </message>
    <message>
        <source>Campaign figures</source>
        <translation>キャンペーンの図</translation>
    </message>
    <message>
        <source>Figure %1: %2 (%3)</source>
        <translation>図 %1: %2（%3）</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>ラン %1</translation>
    </message>
    <message>
        <source>Figure %1: %2 of run %3</source>
        <translation>図 %1: ラン %3 の%2</translation>
    </message>
    <message>
        <source>Shaft-line model</source>
        <translation>軸系モデル</translation>
    </message>
    <message>
        <source>Figure %1: mode shapes (the inertia ring as its own degree of freedom on the fluid&apos;s k(f)) and receptance at the pulley</source>
        <translation>図 %1: 固有モード形（慣性リングは流体の k(f) で結ばれた独立の自由度）とプーリでのレセプタンス</translation>
    </message>
    <message>
        <source>SYNTHETIC DATA - </source>
        <translation>合成データ - </translation>
    </message>
    <message>
        <source>page %1</source>
        <translation>%1 ページ</translation>
    </message>
    <message>
        <source>f [%1]</source>
        <translation>f [%1]</translation>
    </message>
</context>
<context>
    <name>torsion::app::BrowserDock</name>
    <message>
        <source>Peripheral-gap series (P)</source>
        <translation>周方向すきまシリーズ（P）</translation>
    </message>
    <message>
        <source>Lateral-gap series (L)</source>
        <translation>側面すきまシリーズ（L）</translation>
    </message>
    <message>
        <source>Standard damper (S)</source>
        <translation>標準ダンパ（S）</translation>
    </message>
    <message>
        <source>Campaign</source>
        <translation>キャンペーン</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>ラン</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation>封入油</translation>
    </message>
    <message>
        <source>ν [m²/s]</source>
        <translation>ν [m²/s]</translation>
    </message>
    <message>
        <source>k [N m/rad]</source>
        <translation>k [N m/rad]</translation>
    </message>
    <message>
        <source>c [N m s/rad]</source>
        <translation>c [N m s/rad]</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状態</translation>
    </message>
    <message>
        <source>Fluid %1 (%2 m²/s)</source>
        <translation>封入油 %1（%2 m²/s）</translation>
    </message>
    <message>
        <source>analysed (%1 points)</source>
        <translation>解析済み（%1 点）</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>未解析</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>除外</translation>
    </message>
</context>
<context>
    <name>torsion::app::Commands</name>
    <message>
        <source>Include %1</source>
        <translation>%1 を含める</translation>
    </message>
    <message>
        <source>Exclude %1</source>
        <translation>%1 を除外</translation>
    </message>
    <message>
        <source>Edit notes of %1</source>
        <translation>%1 のメモを編集</translation>
    </message>
    <message>
        <source>Set viscosity of %1</source>
        <translation>%1 の粘度を設定</translation>
    </message>
    <message>
        <source>Set ring inertia of %1</source>
        <translation>%1 のリング慣性モーメントを設定</translation>
    </message>
    <message>
        <source>Add run %1</source>
        <translation>ラン %1 を追加</translation>
    </message>
    <message>
        <source>Choose the rings of %1</source>
        <translation>%1 のリングを選択</translation>
    </message>
    <message>
        <source>Add figure %1</source>
        <translation>図 %1 を追加</translation>
    </message>
    <message>
        <source>Apply damper design %1</source>
        <translation>ダンパ設計 %1 を適用</translation>
    </message>
    <message>
        <source>Use the fitted fluid laws</source>
        <translation>当てはめた流体則を使用</translation>
    </message>
</context>
<context>
    <name>torsion::app::ComparisonTab</name>
    <message>
        <source>Order:</source>
        <translation>次数:</translation>
    </message>
    <message>
        <source>at:</source>
        <translation>位置:</translation>
    </message>
    <message>
        <source>The station of the shaft-line model (or the inertia ring) whose computed amplitude is shown; the run is measured at the damper casing (casing channel) and the ring (ring channel)</source>
        <translation>計算振幅を表示する軸系モデルのステーション（または慣性リング）。ランはダンパケーシング（casing チャネル）とリング（ring チャネル）で計測されています</translation>
    </message>
    <message>
        <source>Shaft loads:</source>
        <translation>軸負荷:</translation>
    </message>
    <message>
        <source>not shown</source>
        <translation>表示しない</translation>
    </message>
    <message>
        <source>Vibratory torque</source>
        <translation>振動トルク</translation>
    </message>
    <message>
        <source>Nominal shear stress</source>
        <translation>公称せん断応力</translation>
    </message>
    <message>
        <source>%1 (measured: casing)</source>
        <translation>%1（計測: ケーシング）</translation>
    </message>
    <message>
        <source>inertia ring (measured: ring)</source>
        <translation>慣性リング（計測: リング）</translation>
    </message>
    <message>
        <source>Choose a run in the browser: its tracked orders are compared here.</source>
        <translation>ブラウザでランを選んでください。そのトラックの次数をここで比較します。</translation>
    </message>
</context>
<context>
    <name>torsion::app::CoreAdapters</name>
    <message>
        <source>order %1 peak (model)</source>
        <translation>%1 次のピーク（モデル）</translation>
    </message>
    <message>
        <source>synthesised over orders %1 to %2</source>
        <translation>%1 次から %2 次までの合成</translation>
    </message>
    <message>
        <source>The model has no engine data: no excitation.</source>
        <translation>モデルにエンジンデータがないため、加振力がありません。</translation>
    </message>
    <message>
        <source>Peak shear stress [MPa]</source>
        <translation>最大せん断応力 [MPa]</translation>
    </message>
    <message>
        <source>Peak casing amplitude [mrad]</source>
        <translation>最大ケーシング振幅 [mrad]</translation>
    </message>
    <message>
        <source>Peak heat load [W/m^2]</source>
        <translation>最大熱負荷 [W/m^2]</translation>
    </message>
    <message>
        <source>Peak receptance [rad/(N m)]</source>
        <translation>最大レセプタンス [rad/(N m)]</translation>
    </message>
    <message>
        <source>Ring mass [kg]</source>
        <translation>リング質量 [kg]</translation>
    </message>
    <message>
        <source>Ring inertia [kg m^2]</source>
        <translation>リング慣性モーメント [kg m^2]</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>成立</translation>
    </message>
    <message>
        <source>%1 designs, %2 feasible, %3 on the Pareto front; heat-load limit %4 W/m^2</source>
        <translation>設計 %1 件、成立 %2 件、パレートフロント上 %3 件、熱負荷の上限 %4 W/m^2</translation>
    </message>
</context>
<context>
    <name>torsion::app::DesignPanel</name>
    <message>
        <source>Peak shear stress</source>
        <translation>最大せん断応力</translation>
    </message>
    <message>
        <source>Peak casing amplitude</source>
        <translation>最大ケーシング振幅</translation>
    </message>
    <message>
        <source>Peak heat load</source>
        <translation>最大熱負荷</translation>
    </message>
    <message>
        <source>The fluid law of the designs: a law fitted to the campaign (Analysis &gt; fit), or the model&apos;s own fluid model</source>
        <translation>設計に用いる流体則: キャンペーンに当てはめた流体則（解析 &gt; 当てはめ）、またはモデル自身の流体モデル</translation>
    </message>
    <message>
        <source>Every catalogue fluid</source>
        <translation>カタログの全流体</translation>
    </message>
    <message>
        <source>Also try each fluid of the catalogue: its fitted law, or the chosen law scaled to its viscosity</source>
        <translation>カタログの各流体も試します: その流体の当てはめ則、または選んだ則をその粘度に換算したもの</translation>
    </message>
    <message>
        <source> W/m^2</source>
        <translation> W/m^2</translation>
    </message>
    <message>
        <source>Damper heat load per wetted area above which a design is infeasible. The default is an assumption (README, &quot;Damper design search&quot;): use the damper maker&apos;s figure.</source>
        <translation>これを超えると設計が成り立たない、ぬれ面積あたりのダンパ熱負荷。既定値は仮定です（README の「Damper design search」）。ダンパメーカーの値を使ってください。</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>探索</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>目的</translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation>封入油</translation>
    </message>
    <message>
        <source>Heat limit</source>
        <translation>熱負荷の上限</translation>
    </message>
    <message>
        <source>Vary</source>
        <translation>変化させる量</translation>
    </message>
    <message>
        <source>From</source>
        <translation>取得元</translation>
    </message>
    <message>
        <source>To</source>
        <translation>終了値</translation>
    </message>
    <message>
        <source>Values</source>
        <translation>値の数</translation>
    </message>
    <message>
        <source>Tick the quantities to vary, set their ranges and press Search.</source>
        <translation>変化させる量にチェックを入れ、範囲を設定して「探索」を押してください。</translation>
    </message>
    <message>
        <source>Double-click a design to apply it to the model</source>
        <translation>設計をダブルクリックするとモデルに適用します</translation>
    </message>
    <message>
        <source>The search failed: %1</source>
        <translation>探索に失敗しました: %1</translation>
    </message>
    <message>
        <source>The search was cancelled.</source>
        <translation>探索は中止されました。</translation>
    </message>
    <message>
        <source>The model&apos;s fluid (%1)</source>
        <translation>モデルの流体（%1）</translation>
    </message>
    <message>
        <source>%1, fitted at %2 K</source>
        <translation>%1、%2 K で当てはめ</translation>
    </message>
    <message>
        <source>None: constant k, c only</source>
        <translation>なし: 一定の k, c のみ</translation>
    </message>
    <message>
        <source>Not searched: %1</source>
        <translation>探索していません: %1</translation>
    </message>
    <message>
        <source>Searching ...</source>
        <translation>探索中 ...</translation>
    </message>
    <message>
        <source>. Best: %1, %2 %3 (the model&apos;s damper: %4). Click a design to apply it.</source>
        <translation>。最良: %1、%2 %3（モデルのダンパ: %4）。設計をクリックすると適用します。</translation>
    </message>
    <message>
        <source>. No feasible design.</source>
        <translation>。成り立つ設計はありません。</translation>
    </message>
    <message>
        <source>. No feasible design: %1 of them: %2.</source>
        <translation>。成り立つ設計はありません: そのうち %1 件が %2。</translation>
    </message>
    <message>
        <source>The document is read-only: the design was not applied.</source>
        <translation>ドキュメントは読み取り専用です。設計は適用されていません。</translation>
    </message>
    <message>
        <source>Design %1 is not feasible (%2): not applied.</source>
        <translation>設計 %1 は成り立ちません（%2）。適用しませんでした。</translation>
    </message>
    <message>
        <source>Applied design %1 (%2) to the model; Edit &gt; Undo restores the damper.</source>
        <translation>設計 %1（%2）をモデルに適用しました。編集 &gt; 元に戻す でダンパを戻せます。</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>適用されませんでした: %1</translation>
    </message>
</context>
<context>
    <name>torsion::app::DisplayUnitChoices</name>
    <message>
        <source>Angles</source>
        <translation>角度</translation>
    </message>
    <message>
        <source>Angles in:</source>
        <translation>角度の単位:</translation>
    </message>
    <message>
        <source>Unit of torsional displacements and amplitudes (phases and crank angles stay in degrees)</source>
        <translation>ねじれ角・振幅の単位（位相とクランク角は度のまま）</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>mrad</source>
        <translation>mrad</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <source>Speeds</source>
        <translation>回転速度</translation>
    </message>
    <message>
        <source>Speeds in:</source>
        <translation>回転速度の単位:</translation>
    </message>
    <message>
        <source>Unit of engine speed</source>
        <translation>エンジン回転速度の単位</translation>
    </message>
    <message>
        <source>r/min</source>
        <translation>r/min</translation>
    </message>
    <message>
        <source>Hz (rev/s)</source>
        <translation>Hz（rev/s）</translation>
    </message>
    <message>
        <source>Frequencies</source>
        <translation>周波数</translation>
    </message>
    <message>
        <source>Frequencies in:</source>
        <translation>周波数の単位:</translation>
    </message>
    <message>
        <source>Unit of frequencies (natural frequencies, spectra, k(f))</source>
        <translation>周波数の単位（固有振動数、スペクトル、k(f)）</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>cycles/min (cpm)</source>
        <translation>cycles/min（cpm）</translation>
    </message>
</context>
<context>
    <name>torsion::app::DocumentSession</name>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>%1 の読み込みを中止しました</translation>
    </message>
    <message>
        <source>Opening %1 cancelled</source>
        <translation>%1 を開くのを中止しました</translation>
    </message>
    <message>
        <source>Recover unsaved changes</source>
        <translation>未保存の変更の復元</translation>
    </message>
    <message>
        <source>%1 has unsaved changes autosaved on %2 (TorsionBench was not closed normally). Restore them?</source>
        <translation>%1 には %2 に自動保存された未保存の変更があります（TorsionBench が正常に終了しませんでした）。復元しますか？</translation>
    </message>
    <message>
        <source>Cannot restore the autosave %1: %2. The saved file is opened instead.</source>
        <translation>自動保存 %1 を復元できません: %2。保存済みのファイルを開きます。</translation>
    </message>
    <message>
        <source>Autosaved changes of %1 discarded</source>
        <translation>%1 の自動保存された変更を破棄しました</translation>
    </message>
    <message>
        <source>Cannot open file</source>
        <translation>ファイルを開けません</translation>
    </message>
    <message>
        <source>Unsaved changes of %1 restored from its autosave; save to keep them</source>
        <translation>%1 の未保存の変更を自動保存から復元しました。残すには保存してください</translation>
    </message>
    <message>
        <source>%1 is being edited by another running TorsionBench (%2). It is opened read-only: edits are disabled and nothing is autosaved. Use &quot;Save campaign as&quot; to keep a copy under another name.</source>
        <translation>%1 は実行中の別の TorsionBench（%2）で編集中です。読み取り専用で開きました。編集と自動保存は無効です。コピーを残すには「キャンペーンに名前を付けて保存」を使ってください。</translation>
    </message>
    <message>
        <source>The folder of %1 is not writable (%2). The campaign is opened read-only: edits are disabled and nothing is autosaved. Use &quot;Save campaign as&quot; to keep a copy elsewhere.</source>
        <translation>%1 のフォルダに書き込めません（%2）。キャンペーンを読み取り専用で開きました。編集と自動保存は無効です。コピーを残すには「キャンペーンに名前を付けて保存」で別の場所に保存してください。</translation>
    </message>
    <message>
        <source>Campaign opened read-only</source>
        <translation>キャンペーンを読み取り専用で開きました</translation>
    </message>
    <message>
        <source>%1 (%2 MiB)</source>
        <translation>%1（%2 MiB）</translation>
    </message>
    <message>
        <source>Large file</source>
        <translation>大きなファイル</translation>
    </message>
    <message>
        <source>Files larger than %1 MiB (%2 MiB in all):
%3

Loading them can take long and use much memory. Load anyway?</source>
        <translation>%1 MiB を超えるファイルがあります（合計 %2 MiB）:
%3

読み込みには時間と多くのメモリが必要になることがあります。読み込みますか？</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自動保存に失敗しました: %1</translation>
    </message>
    <message>
        <source>Unsaved changes autosaved to %1</source>
        <translation>未保存の変更を %1 に自動保存しました</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>The campaign &quot;%1&quot; has unsaved changes. Save them before closing it?</source>
        <translation>キャンペーン「%1」に未保存の変更があります。閉じる前に保存しますか？</translation>
    </message>
    <message>
        <source>Unsaved changes of %1 discarded</source>
        <translation>%1 の未保存の変更を破棄しました</translation>
    </message>
    <message>
        <source>Save campaign</source>
        <translation>キャンペーンを保存</translation>
    </message>
    <message>
        <source>Campaign files (*.json)</source>
        <translation>キャンペーンファイル (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>保存できません</translation>
    </message>
    <message>
        <source>The demo campaign is regenerated data and may be replaced when TorsionBench is updated. Save your changes under another name.</source>
        <translation>デモキャンペーンは再生成されるデータで、TorsionBench の更新時に置き換えられることがあります。変更は別の名前で保存してください。</translation>
    </message>
    <message>
        <source>Cannot save to %1: it is being edited by another running TorsionBench (%2).</source>
        <translation>%1 に保存できません: 実行中の別の TorsionBench（%2）で編集中です。</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Import of %1 cancelled</source>
        <translation>%1 のインポートを中止しました</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Cannot add the run</source>
        <translation>ランを追加できません</translation>
    </message>
    <message>
        <source>The campaign is read-only.</source>
        <translation>キャンペーンは読み取り専用です。</translation>
    </message>
    <message>
        <source>Added %1 to the campaign (imported with the %2 reader)</source>
        <translation>%1 をキャンペーンに追加しました（%2 リーダでインポート）</translation>
    </message>
</context>
<context>
    <name>torsion::app::ImportDialog</name>
    <message>
        <source>Casing</source>
        <translation>ケーシング</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Speed reference</source>
        <translation>回転速度基準</translation>
    </message>
    <message>
        <source>Tacho</source>
        <translation>回転パルス</translation>
    </message>
    <message>
        <source>Angular displacement</source>
        <translation>角変位</translation>
    </message>
    <message>
        <source>Angular speed</source>
        <translation>角速度</translation>
    </message>
    <message>
        <source>Pulse edge times</source>
        <translation>パルスエッジ時刻</translation>
    </message>
    <message>
        <source>Pulse counter ticks</source>
        <translation>パルスカウンタ値</translation>
    </message>
    <message>
        <source>Tacho square wave</source>
        <translation>回転パルス矩形波</translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation>封入油</translation>
    </message>
    <message>
        <source>Kinematic viscosity</source>
        <translation>動粘度</translation>
    </message>
    <message>
        <source>Fluid density</source>
        <translation>封入油の密度</translation>
    </message>
    <message>
        <source>Ring inertia</source>
        <translation>リング慣性モーメント</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Steady speed [rpm]</source>
        <translation>定常回転速度 [rpm]</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>負荷</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>メモ</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation>%1: 「%2」は数値ではありません</translation>
    </message>
    <message>
        <source>The remembered profile could not be read (%1); using the suggestion.</source>
        <translation>記憶されたプロファイルを読み込めません（%1）。提案を使用します。</translation>
    </message>
    <message>
        <source>Pre-filled with the profile last used for %1 files (&quot;%2&quot;); the suggestion&apos;s notes follow.</source>
        <translation>%1 ファイルで前回使用したプロファイル（「%2」）で入力しました。以下は提案の注記です。</translation>
    </message>
    <message>
        <source>The profile last used for %1 files does not fit this file (a channel it maps is missing); the suggestion is shown.</source>
        <translation>%1 ファイルで前回使用したプロファイルはこのファイルに合いません（割り当てたチャンネルがありません）。提案を表示します。</translation>
    </message>
    <message>
        <source>Preview failed: %1</source>
        <translation>プレビューに失敗しました: %1</translation>
    </message>
    <message>
        <source>Imported with warnings</source>
        <translation>警告付きでインポートしました</translation>
    </message>
    <message>
        <source>%1 was imported with these warnings:
%2</source>
        <translation>%1 は次の警告付きでインポートされました:
%2</translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation>インポートできません</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>%1 のインポート</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>時間 [s]</translation>
    </message>
    <message>
        <source>Value [file units]</source>
        <translation>値 [ファイルの単位]</translation>
    </message>
    <message>
        <source>Channels in the file</source>
        <translation>ファイル内のチャンネル</translation>
    </message>
    <message>
        <source>Preview of the selected channels (file units)</source>
        <translation>選択したチャンネルのプレビュー（ファイルの単位）</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>キー</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <source>Channel mapping</source>
        <translation>チャンネル割り当て</translation>
    </message>
    <message>
        <source>Run metadata</source>
        <translation>ランのメタデータ</translation>
    </message>
    <message>
        <source>File metadata</source>
        <translation>ファイルのメタデータ</translation>
    </message>
    <message>
        <source>&amp;Load profile...</source>
        <translation>プロファイルを読み込む(&amp;L)...</translation>
    </message>
    <message>
        <source>&amp;Save profile...</source>
        <translation>プロファイルを保存(&amp;S)...</translation>
    </message>
    <message>
        <source>Load import profile</source>
        <translation>インポートプロファイルを読み込む</translation>
    </message>
    <message>
        <source>Import profiles (*.json);;All files (*)</source>
        <translation>インポートプロファイル (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Save import profile</source>
        <translation>インポートプロファイルを保存</translation>
    </message>
    <message>
        <source>Import profiles (*.json)</source>
        <translation>インポートプロファイル (*.json)</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>インポート(&amp;I)</translation>
    </message>
    <message>
        <source>Profile name:</source>
        <translation>プロファイル名:</translation>
    </message>
    <message>
        <source>Roles</source>
        <translation>役割</translation>
    </message>
    <message>
        <source>Source channel</source>
        <translation>元チャンネル</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>物理量</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>単位</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>倍率</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>オフセット</translation>
    </message>
    <message>
        <source>Pulses per rev</source>
        <translation>1 回転あたりのパルス数</translation>
    </message>
    <message>
        <source>Counter clock [Hz]</source>
        <translation>カウンタクロック [Hz]</translation>
    </message>
    <message>
        <source>Counter values</source>
        <translation>カウンタ値</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>しきい値</translation>
    </message>
    <message>
        <source>Time stamps</source>
        <translation>時刻</translation>
    </message>
    <message>
        <source>Periods</source>
        <translation>周期</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <source>Time base</source>
        <translation>時間軸</translation>
    </message>
    <message>
        <source>The file&apos;s own (per channel)</source>
        <translation>ファイルの時間軸（チャンネルごと）</translation>
    </message>
    <message>
        <source>A time channel</source>
        <translation>時間チャンネル</translation>
    </message>
    <message>
        <source>Start and interval given here</source>
        <translation>ここで指定する開始時刻と間隔</translation>
    </message>
    <message>
        <source>Time from:</source>
        <translation>時間の取得元:</translation>
    </message>
    <message>
        <source>Time channel:</source>
        <translation>時間チャンネル:</translation>
    </message>
    <message>
        <source>Its unit:</source>
        <translation>その単位:</translation>
    </message>
    <message>
        <source>Start [s]:</source>
        <translation>開始 [s]:</translation>
    </message>
    <message>
        <source>Interval [s]:</source>
        <translation>間隔 [s]:</translation>
    </message>
    <message>
        <source>From</source>
        <translation>取得元</translation>
    </message>
    <message>
        <source>File field</source>
        <translation>ファイルの項目</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>未設定</translation>
    </message>
    <message>
        <source>value</source>
        <translation>値</translation>
    </message>
    <message>
        <source>file field</source>
        <translation>ファイルの項目</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Format: %2 (reader &quot;%3&quot;), channels: %4</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;形式: %2（リーダ「%3」）、チャンネル数: %4</translation>
    </message>
    <message>
        <source>(not mapped)</source>
        <translation>（割り当てなし）</translation>
    </message>
    <message>
        <source>The suggestion is incomplete: map at least the casing and the ring with their units.</source>
        <translation>提案は不完全です。少なくともケーシングとリングを単位とともに割り当ててください。</translation>
    </message>
    <message>
        <source>Reader: %1</source>
        <translation>リーダ: %1</translation>
    </message>
    <message>
        <source>%1 (not in this file)</source>
        <translation>%1（このファイルにはありません）</translation>
    </message>
    <message>
        <source>%1 scale</source>
        <translation>%1 の倍率</translation>
    </message>
    <message>
        <source>%1 offset</source>
        <translation>%1 のオフセット</translation>
    </message>
    <message>
        <source>%1 counter clock</source>
        <translation>%1 のカウンタクロック</translation>
    </message>
    <message>
        <source>%1 threshold</source>
        <translation>%1 のしきい値</translation>
    </message>
    <message>
        <source>Time base start</source>
        <translation>時間軸の開始</translation>
    </message>
    <message>
        <source>Time base interval</source>
        <translation>時間軸の間隔</translation>
    </message>
    <message>
        <source>Cannot save the profile</source>
        <translation>プロファイルを保存できません</translation>
    </message>
    <message>
        <source>Profile saved to %1</source>
        <translation>プロファイルを %1 に保存しました</translation>
    </message>
    <message>
        <source>The profile %1 was written for the reader &quot;%2&quot;; this file is read by &quot;%3&quot;.</source>
        <translation>プロファイル %1 はリーダ「%2」用です。このファイルは「%3」で読み込まれます。</translation>
    </message>
    <message>
        <source>Cannot load the profile</source>
        <translation>プロファイルを読み込めません</translation>
    </message>
    <message>
        <source>Profile loaded from %1</source>
        <translation>プロファイルを %1 から読み込みました</translation>
    </message>
    <message>
        <source>Reading the channels for the preview...</source>
        <translation>プレビュー用にチャンネルを読み込んでいます...</translation>
    </message>
    <message>
        <source>Sample</source>
        <translation>サンプル</translation>
    </message>
    <message>
        <source>Select channels in the table to preview them.</source>
        <translation>表でチャンネルを選択するとプレビューされます。</translation>
    </message>
    <message>
        <source>Add to campaign &quot;%1&quot;</source>
        <translation>キャンペーン「%1」に追加</translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation>インポート中...</translation>
    </message>
    <message>
        <source>no unit</source>
        <translation>単位なし</translation>
    </message>
    <message>
        <source>Value [%1]</source>
        <translation>値 [%1]</translation>
    </message>
</context>
<context>
    <name>torsion::app::LogDock</name>
    <message>
        <source>Messages</source>
        <translation>メッセージ</translation>
    </message>
    <message>
        <source>error</source>
        <translation>エラー</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>info</source>
        <translation>情報</translation>
    </message>
</context>
<context>
    <name>torsion::app::MainWindow</name>
    <message>
        <source>Cancel</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Stop the running analysis</source>
        <translation>実行中の解析を中止します</translation>
    </message>
    <message>
        <source>Demo campaign ready: %1</source>
        <translation>デモキャンペーンの準備ができました: %1</translation>
    </message>
    <message>
        <source>Cannot create the demo campaign: %1</source>
        <translation>デモキャンペーンを作成できません: %1</translation>
    </message>
    <message>
        <source>Demo generation cancelled</source>
        <translation>デモの生成を中止しました</translation>
    </message>
    <message>
        <source>Analysing %p %</source>
        <translation>解析中 %p %</translation>
    </message>
    <message>
        <source>analysed</source>
        <translation>解析済み</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Campaign analysed: %1 runs in %2 s, %3 failed</source>
        <translation>キャンペーン解析完了: %1 ラン、%2 秒、失敗 %3 件</translation>
    </message>
    <message>
        <source>Campaign analysis failed: %1</source>
        <translation>キャンペーン解析に失敗しました: %1</translation>
    </message>
    <message>
        <source>Campaign analysis cancelled</source>
        <translation>キャンペーン解析を中止しました</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open campaign or run...</source>
        <translation>キャンペーン／ランを開く(&amp;O)...</translation>
    </message>
    <message>
        <source>Open campaign or run</source>
        <translation>キャンペーン／ランを開く</translation>
    </message>
    <message>
        <source>Open &amp;demo campaign</source>
        <translation>デモキャンペーンを開く(&amp;D)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <source>Save campaign &amp;as...</source>
        <translation>キャンペーンに名前を付けて保存(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Export figure...</source>
        <translation>図をエクスポート(&amp;E)...</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Export figure &amp;data (CSV)...</source>
        <translation>図のデータをエクスポート（CSV）(&amp;D)...</translation>
    </message>
    <message>
        <source>Export &amp;all figures...</source>
        <translation>すべての図をエクスポート(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Copy figure</source>
        <translation>図をコピー(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>解析(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Analyse campaign</source>
        <translation>キャンペーンを解析(&amp;A)</translation>
    </message>
    <message>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>中止(&amp;C)</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>設定(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>システムの既定</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <source>The language changes when TorsionBench is restarted.</source>
        <translation>言語は TorsionBench の再起動後に切り替わります。</translation>
    </message>
    <message>
        <source>Figure &amp;size</source>
        <translation>図の大きさ(&amp;S)</translation>
    </message>
    <message>
        <source>Single column (90 mm)</source>
        <translation>1 段組（90 mm）</translation>
    </message>
    <message>
        <source>Double column (190 mm)</source>
        <translation>2 段組（190 mm）</translation>
    </message>
    <message>
        <source>Figure &amp;resolution...</source>
        <translation>図の解像度(&amp;R)...</translation>
    </message>
    <message>
        <source>Figure resolution</source>
        <translation>図の解像度</translation>
    </message>
    <message>
        <source>PNG resolution [dpi]:</source>
        <translation>PNG の解像度 [dpi]:</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About TorsionBench</source>
        <translation>TorsionBench について(&amp;A)</translation>
    </message>
    <message>
        <source>About TorsionBench</source>
        <translation>TorsionBench について</translation>
    </message>
    <message>
        <source>&lt;b&gt;TorsionBench %1&lt;/b&gt;&lt;p&gt;Torsional-vibration workbench for viscous crankshaft dampers measured by the two-point method.&lt;/p&gt;&lt;p&gt;The demo campaign is synthetic data generated from the paper&apos;s test matrix (Kodama &amp;amp; Honda 2018).&lt;/p&gt;</source>
        <translation>&lt;b&gt;TorsionBench %1&lt;/b&gt;&lt;p&gt;2 点同時計測法で計測したクランク軸用粘性ダンパのためのねじり振動ワークベンチ。&lt;/p&gt;&lt;p&gt;デモキャンペーンは論文の試験マトリクス（Kodama &amp;amp; Honda 2018）から生成した合成データです。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>no campaign</source>
        <translation>キャンペーンなし</translation>
    </message>
    <message>
        <source> (synthetic demo data)</source>
        <translation>（合成デモデータ）</translation>
    </message>
    <message>
        <source>Preparing the demo campaign...</source>
        <translation>デモキャンペーンを準備しています...</translation>
    </message>
    <message>
        <source>Opening the demo campaign in %1</source>
        <translation>%1 のデモキャンペーンを開いています</translation>
    </message>
    <message>
        <source>Generating demo %1/%2</source>
        <translation>デモを生成中 %1/%2</translation>
    </message>
    <message>
        <source>Opened %1 (%2 runs)</source>
        <translation>%1 を開きました（%2 ラン）</translation>
    </message>
    <message>
        <source>No model lines in the Campbell diagram: %1</source>
        <translation>キャンベル線図にモデルの線を描けません: %1</translation>
    </message>
    <message>
        <source>Open a campaign to analyse it</source>
        <translation>解析するにはキャンペーンを開いてください</translation>
    </message>
    <message>
        <source>Analysing...</source>
        <translation>解析中...</translation>
    </message>
    <message>
        <source>Export figure</source>
        <translation>図をエクスポート</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG 画像 (*.png);;SVG ベクター画像 (*.svg);;PDF 文書 (*.pdf)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>エクスポートに失敗しました</translation>
    </message>
    <message>
        <source>Export figure data</source>
        <translation>図のデータをエクスポート</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export all figures to</source>
        <translation>すべての図のエクスポート先</translation>
    </message>
    <message>
        <source>Exported %1 figures to %2</source>
        <translation>%1 枚の図を %2 にエクスポートしました</translation>
    </message>
    <message>
        <source>Figure copied to the clipboard (image and CSV data)</source>
        <translation>図をクリップボードにコピーしました（画像と CSV データ）</translation>
    </message>
    <message>
        <source>&amp;Save campaign</source>
        <translation>キャンペーンを保存(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Autosave interval...</source>
        <translation>自動保存の間隔(&amp;A)...</translation>
    </message>
    <message>
        <source>Autosave</source>
        <translation>自動保存</translation>
    </message>
    <message>
        <source>Autosave edited campaigns every [s] (0 = off):</source>
        <translation>編集中のキャンペーンを自動保存する間隔 [s]（0 = しない）:</translation>
    </message>
    <message>
        <source>Ask before loading &amp;large files...</source>
        <translation>大きなファイルの読み込み前に確認(&amp;L)...</translation>
    </message>
    <message>
        <source>Large files</source>
        <translation>大きなファイル</translation>
    </message>
    <message>
        <source>Ask before loading files larger than [MiB] (0 = never):</source>
        <translation>読み込み前に確認するファイルの大きさ [MiB]（0 = 確認しない）:</translation>
    </message>
    <message>
        <source> (read-only)</source>
        <translation>（読み取り専用）</translation>
    </message>
    <message>
        <source>%1%2%3[*] - TorsionBench</source>
        <translation>%1%2%3[*] - TorsionBench</translation>
    </message>
    <message>
        <source>&amp;Import measurement...</source>
        <translation>計測データをインポート(&amp;I)...</translation>
    </message>
    <message>
        <source>Import measurement</source>
        <translation>計測データのインポート</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)...</source>
        <translation>レポートを出力（PDF）(&amp;R)...</translation>
    </message>
    <message>
        <source>&amp;Use fitted fluid laws in the model</source>
        <translation>当てはめた流体則をモデルで使用(&amp;U)</translation>
    </message>
    <message>
        <source>Figs. 3-4 then compute the casing amplitude from the fitted k(f), c(f) of each run&apos;s fluid instead of one constant pair</source>
        <translation>図 3-4 のケーシング振幅を、一定の k, c の組ではなく各ランの流体に当てはめた k(f), c(f) から計算します</translation>
    </message>
    <message>
        <source>Analyse the campaign first (Analysis &gt; Analyse campaign): the report shows its results.</source>
        <translation>先にキャンペーンを解析してください（解析 &gt; キャンペーンを解析）。レポートにはその結果が載ります。</translation>
    </message>
    <message>
        <source>Export campaign report</source>
        <translation>キャンペーンレポートの出力</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report of %1 pages written to %2</source>
        <translation>%1 ページのレポートを %2 に書き出しました</translation>
    </message>
    <message>
        <source>%1 runs overlaid in %2 ms (drawing on the GUI thread: %3 ms)</source>
        <translation>%1 ランを %2 ms で重ね描きしました（GUI スレッドでの描画: %3 ms）</translation>
    </message>
    <message>
        <source>Overlay: %1</source>
        <translation>重ね描き: %1</translation>
    </message>
</context>
<context>
    <name>torsion::app::ModelDock</name>
    <message>
        <source>Shaft-line model</source>
        <translation>軸系モデル</translation>
    </message>
    <message>
        <source>Modes and FRF</source>
        <translation>モードと周波数応答</translation>
    </message>
    <message>
        <source>Shaft loads</source>
        <translation>軸の負荷</translation>
    </message>
    <message>
        <source>Design</source>
        <translation>設計</translation>
    </message>
    <message>
        <source>No shaft loads: %1</source>
        <translation>軸の負荷なし: %1</translation>
    </message>
    <message>
        <source>Vibratory torque [N m]</source>
        <translation>振動トルク [N m]</translation>
    </message>
    <message>
        <source>Nominal shear stress [MPa]</source>
        <translation>公称せん断応力 [MPa]</translation>
    </message>
    <message>
        <source>The document is read-only: the model was not changed.</source>
        <translation>ドキュメントは読み取り専用です。モデルは変更されていません。</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>適用されませんでした: %1</translation>
    </message>
    <message>
        <source>The model cannot be shown: %1</source>
        <translation>モデルを表示できません: %1</translation>
    </message>
</context>
<context>
    <name>torsion::app::PlotArea</name>
    <message>
        <source>x-axis:</source>
        <translation>横軸:</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>時間 [s]</translation>
    </message>
    <message>
        <source>Crank angle [deg]</source>
        <translation>クランク角 [deg]</translation>
    </message>
    <message>
        <source>Waveform</source>
        <translation>波形</translation>
    </message>
    <message>
        <source>Show phase</source>
        <translation>位相を表示</translation>
    </message>
    <message>
        <source>Order spectrum</source>
        <translation>次数スペクトル</translation>
    </message>
    <message>
        <source>Orders:</source>
        <translation>次数:</translation>
    </message>
    <message>
        <source>Major orders (3, 4.5, 6, 7.5, 9)</source>
        <translation>主要次数（3, 4.5, 6, 7.5, 9）</translation>
    </message>
    <message>
        <source>Orders 4.5-9 (first mode)</source>
        <translation>4.5～9 次（1 次モード）</translation>
    </message>
    <message>
        <source>All orders</source>
        <translation>全次数</translation>
    </message>
    <message>
        <source>Show ring</source>
        <translation>リングを表示</translation>
    </message>
    <message>
        <source>Order tracks</source>
        <translation>次数トラック</translation>
    </message>
    <message>
        <source>Order map</source>
        <translation>次数マップ</translation>
    </message>
    <message>
        <source>Campbell diagram</source>
        <translation>キャンベル線図</translation>
    </message>
    <message>
        <source>Order:</source>
        <translation>次数:</translation>
    </message>
    <message>
        <source>Order map, casing: %1</source>
        <translation>次数マップ、ケーシング: %1</translation>
    </message>
    <message>
        <source>Campbell diagram, casing: %1</source>
        <translation>キャンベル線図、ケーシング: %1</translation>
    </message>
    <message>
        <source>Rings</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Choose the rings this figure shows (saved with the campaign)</source>
        <translation>この図に表示するリングを選択（キャンペーンに保存されます）</translation>
    </message>
    <message>
        <source>Rings: all</source>
        <translation>リング: すべて</translation>
    </message>
    <message>
        <source>Rings: %1 of %2</source>
        <translation>リング: %2 中 %1</translation>
    </message>
    <message>
        <source>Fluid-law fit</source>
        <translation>流体則の当てはめ</translation>
    </message>
    <message>
        <source>Residuals of the fitted fluid laws: (observed - fitted) / stated error of k and c</source>
        <translation>当てはめた流体則の残差: k と c の（観測値 - 当てはめ値）/ 表示誤差</translation>
    </message>
    <message>
        <source>Double-click: harmonic cursor</source>
        <translation>ダブルクリック: 高調波カーソル</translation>
    </message>
    <message>
        <source>Lines at the multiples of the order double-clicked and their amplitudes; Esc clears them</source>
        <translation>ダブルクリックした次数の整数倍に線とその振幅を表示します。Esc で消去します</translation>
    </message>
    <message>
        <source>Double-click cuts:</source>
        <translation>ダブルクリックで切り出し:</translation>
    </message>
    <message>
        <source>the order → Order tracks</source>
        <translation>次数 → 次数トラック</translation>
    </message>
    <message>
        <source>the speed → Order spectrum</source>
        <translation>回転数 → 次数スペクトル</translation>
    </message>
    <message>
        <source>A double-click on the map cuts the order there (amplitude and phase vs speed) into Order tracks, or the order spectrum of the analysis block at that speed into Order spectrum. A click sets the speed cursor.</source>
        <translation>マップをダブルクリックすると、その位置の次数（回転数に対する振幅と位相）を次数トラックへ、またはその回転数の解析ブロックの次数スペクトルを次数スペクトルへ切り出します。クリックで回転数カーソルを置きます。</translation>
    </message>
    <message>
        <source>order map</source>
        <translation>次数マップ</translation>
    </message>
    <message>
        <source>Cut: order %1</source>
        <translation>切り出し: %1 次</translation>
    </message>
    <message>
        <source>Order %1 cut from the %2: %3</source>
        <translation>%2 から切り出した %1 次: %3</translation>
    </message>
    <message>
        <source>Nothing to cut there: %1</source>
        <translation>そこでは切り出せません: %1</translation>
    </message>
    <message>
        <source>%1 (cut from the %2)</source>
        <translation>%1（%2 から切り出し）</translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation>%1 次</translation>
    </message>
    <message>
        <source>%1 runs, each at its peak speed</source>
        <translation>%1 ラン（各ランのピーク回転数）</translation>
    </message>
    <message>
        <source>%1 runs overlaid</source>
        <translation>%1 ランを重ね描き</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>Measured vs computed</source>
        <translation>計測と計算の比較</translation>
    </message>
</context>
<context>
    <name>torsion::app::PropertiesDock</name>
    <message>
        <source>Run properties</source>
        <translation>ランのプロパティ</translation>
    </message>
    <message>
        <source>Included in the campaign analysis</source>
        <translation>キャンペーン解析に含める</translation>
    </message>
    <message>
        <source>from the fluid catalogue</source>
        <translation>封入油カタログの値</translation>
    </message>
    <message>
        <source>from the run file / ring catalogue</source>
        <translation>ランファイル／リングカタログの値</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>ファイル:</translation>
    </message>
    <message>
        <source>Ring:</source>
        <translation>リング:</translation>
    </message>
    <message>
        <source>Fluid:</source>
        <translation>封入油:</translation>
    </message>
    <message>
        <source>Series:</source>
        <translation>シリーズ:</translation>
    </message>
    <message>
        <source>Viscosity ν [m²/s]:</source>
        <translation>動粘度 ν [m²/s]:</translation>
    </message>
    <message>
        <source>Ring inertia I [kg m²]:</source>
        <translation>リング慣性モーメント I [kg m²]:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>メモ:</translation>
    </message>
    <message>
        <source>Identified:</source>
        <translation>同定結果:</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>未解析</translation>
    </message>
    <message>
        <source>k = %1 N m/rad
c = %2 N m s/rad
fit RMS %3 %</source>
        <translation>k = %1 N m/rad
c = %2 N m s/rad
適合 RMS %3 %</translation>
    </message>
    <message>
        <source>Warnings:</source>
        <translation>警告:</translation>
    </message>
    <message>
        <source>none</source>
        <translation>なし</translation>
    </message>
</context>
<context>
    <name>torsion::app::SettingsDock</name>
    <message>
        <source>Analysis settings</source>
        <translation>解析設定</translation>
    </message>
    <message>
        <source>Engine orders identified per block, e.g. 4.5, 6, 7.5, 9</source>
        <translation>ブロックごとに同定するエンジン次数（例: 4.5, 6, 7.5, 9）</translation>
    </message>
    <message>
        <source> rev</source>
        <translation> 回転</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>all points</source>
        <translation>全点</translation>
    </message>
    <message>
        <source>Logarithmic colour scale</source>
        <translation>対数カラースケール</translation>
    </message>
    <message>
        <source>Analyse campaign</source>
        <translation>キャンペーンを解析</translation>
    </message>
    <message>
        <source>Orders:</source>
        <translation>次数:</translation>
    </message>
    <message>
        <source>Block length:</source>
        <translation>ブロック長:</translation>
    </message>
    <message>
        <source>Block overlap:</source>
        <translation>ブロックの重なり:</translation>
    </message>
    <message>
        <source>Band around f₁:</source>
        <translation>f₁ 周辺の帯域:</translation>
    </message>
</context>
<context>
    <name>torsion::app::SourceChannelModel</name>
    <message>
        <source>unknown</source>
        <translation>不明</translation>
    </message>
    <message>
        <source>time</source>
        <translation>時間</translation>
    </message>
    <message>
        <source>angular displacement</source>
        <translation>角変位</translation>
    </message>
    <message>
        <source>angular speed</source>
        <translation>角速度</translation>
    </message>
    <message>
        <source>pulse edge times</source>
        <translation>パルスエッジ時刻</translation>
    </message>
    <message>
        <source>pulse counter ticks</source>
        <translation>パルスカウンタ値</translation>
    </message>
    <message>
        <source>tacho square wave</source>
        <translation>回転パルス矩形波</translation>
    </message>
    <message>
        <source>vs %1</source>
        <translation>%1 に対して</translation>
    </message>
    <message>
        <source>own abscissa</source>
        <translation>固有の横軸</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>グループ</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>単位</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>サンプル数</translation>
    </message>
    <message>
        <source>dt [s]</source>
        <translation>dt [s]</translation>
    </message>
    <message>
        <source>Quantity (guess)</source>
        <translation>物理量（推定）</translation>
    </message>
</context>
<context>
    <name>torsion::app::UnitsMenu</name>
    <message>
        <source>&amp;Units</source>
        <translation>単位(&amp;U)</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::AmplitudeCurveView</name>
    <message>
        <source>order %1</source>
        <translation>%1 次</translation>
    </message>
    <message>
        <source>all orders</source>
        <translation>全次数</translation>
    </message>
    <message>
        <source>, %1 m²/s</source>
        <translation>、%1 m²/s</translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation>%1 計算</translation>
    </message>
    <message>
        <source>peripheral-gap series</source>
        <translation>周方向すきまシリーズ</translation>
    </message>
    <message>
        <source>lateral-gap series</source>
        <translation>側面すきまシリーズ</translation>
    </message>
    <message>
        <source>all rings</source>
        <translation>全リング</translation>
    </message>
    <message>
        <source>%1, %2 m²/s</source>
        <translation>%1、%2 m²/s</translation>
    </message>
    <message>
        <source>%1, %2 (markers measured, lines computed)</source>
        <translation>%1、%2（記号: 計測、線: 計算）</translation>
    </message>
    <message>
        <source>%1 computed ±%2σ</source>
        <translation>%1 計算値 ±%2σ</translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation>エンジン回転速度 [%1]</translation>
    </message>
    <message>
        <source>Casing amplitude [%1]</source>
        <translation>ケーシング振幅 [%1]</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DesignTableModel</name>
    <message>
        <source>Design</source>
        <translation>設計</translation>
    </message>
    <message>
        <source>Fluid</source>
        <translation>封入油</translation>
    </message>
    <message>
        <source>Peak heat load [W/m^2]</source>
        <translation>最大熱負荷 [W/m^2]</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状態</translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation>パレートフロント</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DesignView</name>
    <message>
        <source>Damper designs: Pareto front</source>
        <translation>ダンパ設計: パレートフロント</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>目的</translation>
    </message>
    <message>
        <source>Infeasible</source>
        <translation>成り立たない設計</translation>
    </message>
    <message>
        <source>Feasible designs</source>
        <translation>成り立つ設計</translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation>パレートフロント</translation>
    </message>
    <message>
        <source>Best</source>
        <translation>最良</translation>
    </message>
    <message>
        <source>Model&apos;s damper</source>
        <translation>モデルのダンパ</translation>
    </message>
    <message>
        <source>design %1</source>
        <translation>設計 %1</translation>
    </message>
    <message>
        <source>fluid %1</source>
        <translation>流体 %1</translation>
    </message>
    <message>
        <source> (click to apply)</source>
        <translation>（クリックで適用）</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::DynamicCharacteristicsView</name>
    <message>
        <source>Kinematic viscosity [m²/s]</source>
        <translation>動粘度 [m²/s]</translation>
    </message>
    <message>
        <source>Torsional stiffness k [N m/rad]</source>
        <translation>ねじり剛性 k [N m/rad]</translation>
    </message>
    <message>
        <source>Torsional damping c [N m s/rad]</source>
        <translation>ねじり減衰係数 c [N m s/rad]</translation>
    </message>
    <message>
        <source>%1 ±1σ</source>
        <translation>%1 ±1σ</translation>
    </message>
    <message>
        <source>ill-conditioned ±1σ</source>
        <translation>悪条件 ±1σ</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;Ill-conditioned:&lt;/b&gt; %1&lt;/font&gt;</source>
        <translation>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;悪条件:&lt;/b&gt; %1&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;Ill-conditioned&lt;/b&gt;&lt;/font&gt;</source>
        <translation>&lt;br&gt;&lt;font color=&apos;#c00000&apos;&gt;&lt;b&gt;悪条件&lt;/b&gt;&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;i&gt;Integer order: carries the tapes&apos; stripe-width error, which is not in the stated uncertainty.&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;i&gt;整数次: テープの縞幅誤差を含み、それは表示した不確かさに含まれていません。&lt;/i&gt;</translation>
    </message>
    <message>
        <source>ill-conditioned: k, c not resolved, not used</source>
        <translation>悪条件: k, c が決まらないため不使用</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Newtonian</source>
        <translation>ニュートン流体</translation>
    </message>
    <message>
        <source>fitted fluid law</source>
        <translation>当てはめた流体則</translation>
    </message>
    <message>
        <source>Newtonian c = K_g ρ ν (nominal ν)</source>
        <translation>ニュートン流体 c = K_g ρ ν（公称 ν）</translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation>周波数 [%1]</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; (series %2), ν = %3 m²/s&lt;br&gt;order %4, f = %5, N = %6&lt;br&gt;k = %7 ± %8 N m/rad&lt;br&gt;c = %9 ± %10 N m s/rad</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;（シリーズ %2）、ν = %3 m²/s&lt;br&gt;%4 次、f = %5、N = %6&lt;br&gt;k = %7 ± %8 N m/rad&lt;br&gt;c = %9 ± %10 N m s/rad</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::FitResidualView</name>
    <message>
        <source>(observed - fitted) / stated error [-]</source>
        <translation>（観測値 - 当てはめ値）/ 表示誤差 [-]</translation>
    </message>
    <message>
        <source>%1: k</source>
        <translation>%1: k</translation>
    </message>
    <message>
        <source>%1: c</source>
        <translation>%1: c</translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation>周波数 [%1]</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::MeasuredComputedView</name>
    <message>
        <source>Engine speed [%1]</source>
        <translation>エンジン回転速度 [%1]</translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation>振幅 [%1]</translation>
    </message>
    <message>
        <source>Measured vs computed</source>
        <translation>計測と計算の比較</translation>
    </message>
    <message>
        <source>%1, order %2 at %3</source>
        <translation>%1、%2 次、%3</translation>
    </message>
    <message>
        <source>markers: measured (%1) ±1σ; line: computed with %2, bands ±1σ and ±2σ</source>
        <translation>記号: 計測（%1）±1σ、線: %2 による計算、帯: ±1σ と ±2σ</translation>
    </message>
    <message>
        <source>not measured at %1: computed with %2 only, bands ±1σ and ±2σ</source>
        <translation>%1 は計測されていません: %2 による計算のみ、帯: ±1σ と ±2σ</translation>
    </message>
    <message>
        <source>computed ±%1σ</source>
        <translation>計算 ±%1σ</translation>
    </message>
    <message>
        <source>computed</source>
        <translation>計算</translation>
    </message>
    <message>
        <source>measured ±1σ</source>
        <translation>計測 ±1σ</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>計測</translation>
    </message>
    <message>
        <source>Residual [%1]</source>
        <translation>残差 [%1]</translation>
    </message>
    <message>
        <source>Residual: RMS %1 %2 (%3 %)</source>
        <translation>残差: RMS %1 %2（%3 %）</translation>
    </message>
    <message>
        <source>Bars: ±1σ of measured and computed together; the percentage is the RMS residual relative to the RMS measured amplitude</source>
        <translation>エラーバー: 計測と計算を合わせた ±1σ。百分率は計測振幅の RMS に対する残差の RMS です</translation>
    </message>
    <message>
        <source>residual ±1σ</source>
        <translation>残差 ±1σ</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ModelView</name>
    <message>
        <source>Mode shapes</source>
        <translation>固有モード形</translation>
    </message>
    <message>
        <source>Relative amplitude [-]</source>
        <translation>相対振幅 [-]</translation>
    </message>
    <message>
        <source>Receptance at the pulley</source>
        <translation>プーリ位置のレセプタンス</translation>
    </message>
    <message>
        <source>Pulley receptance</source>
        <translation>プーリのレセプタンス</translation>
    </message>
    <message>
        <source>Mode %1: damper ring</source>
        <translation>モード %1: ダンパ慣性リング</translation>
    </message>
    <message>
        <source>damper ring</source>
        <translation>ダンパ慣性リング</translation>
    </message>
    <message>
        <source>ring</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation>周波数 [%1]</translation>
    </message>
    <message>
        <source>|Θ/T| [%1/(N m)]</source>
        <translation>|Θ/T| [%1/(N m)]</translation>
    </message>
    <message>
        <source>Mode %1: %2 %3</source>
        <translation>%1 次モード: %2 %3</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderMapView</name>
    <message>
        <source>Engine order [-]</source>
        <translation>エンジン次数 [-]</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>振幅</translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation>振幅 [%1]</translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation>%1 次</translation>
    </message>
    <message>
        <source>order</source>
        <translation>次数</translation>
    </message>
    <message>
        <source>frequency</source>
        <translation>周波数</translation>
    </message>
    <message>
        <source>Frequency [%1]</source>
        <translation>周波数 [%1]</translation>
    </message>
    <message>
        <source>Mode %1: %2 %3</source>
        <translation>%1 次モード: %2 %3</translation>
    </message>
    <message>
        <source>f%1 = %2 %3</source>
        <translation>f%1 = %2 %3</translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation>エンジン回転速度 [%1]</translation>
    </message>
    <message>
        <source>Speed %1 %2, %3 %4, amplitude %5 %6</source>
        <translation>回転速度 %1 %2、%3 %4、振幅 %5 %6</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderSpectrumView</name>
    <message>
        <source>Engine order [-]</source>
        <translation>エンジン次数 [-]</translation>
    </message>
    <message>
        <source>Phase [deg]</source>
        <translation>位相 [deg]</translation>
    </message>
    <message>
        <source>Casing</source>
        <translation>ケーシング</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Casing phase</source>
        <translation>ケーシング位相</translation>
    </message>
    <message>
        <source>Ring phase</source>
        <translation>リング位相</translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation>振幅 [%1]</translation>
    </message>
    <message>
        <source>Harmonic cursor</source>
        <translation>高調波カーソル</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Harmonic cursor: fundamental order %1</source>
        <translation>高調波カーソル: 基本次数 %1</translation>
    </message>
    <message>
        <source>
…</source>
        <translation>
…</translation>
    </message>
    <message>
        <source>
%1× (order %2): casing %3, ring %4</source>
        <translation>
%1× (次数 %2): ケーシング %3、リング %4</translation>
    </message>
    <message>
        <source>%1 casing, %2</source>
        <translation>%1 ケーシング、%2</translation>
    </message>
    <message>
        <source>%1 ring, %2</source>
        <translation>%1 リング、%2</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::OrderTrackView</name>
    <message>
        <source>Order %1 ring</source>
        <translation>%1 次 リング</translation>
    </message>
    <message>
        <source>Order %1</source>
        <translation>%1 次</translation>
    </message>
    <message>
        <source>solid with markers: casing, dashed: ring</source>
        <translation>実線と記号: ケーシング、破線: リング</translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation>エンジン回転速度 [%1]</translation>
    </message>
    <message>
        <source>Amplitude [%1]</source>
        <translation>振幅 [%1]</translation>
    </message>
    <message>
        <source>Phase [deg]</source>
        <translation>位相 [deg]</translation>
    </message>
    <message>
        <source>Order %1 phase [deg]</source>
        <translation>%1 次 位相 [deg]</translation>
    </message>
    <message>
        <source>Order %1 ring phase [deg]</source>
        <translation>%1 次 リング位相 [deg]</translation>
    </message>
    <message>
        <source>%1 casing</source>
        <translation>%1 ケーシング</translation>
    </message>
    <message>
        <source>%1 ring</source>
        <translation>%1 リング</translation>
    </message>
    <message>
        <source>Order %1 of %2 runs overlaid</source>
        <translation>%2 ランの %1 次を重ね描き</translation>
    </message>
    <message>
        <source>None of the overlaid runs has a track of the chosen orders</source>
        <translation>重ね描きしたランには選択した次数のトラックがありません</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::PlotView</name>
    <message>
        <source>Cursor A</source>
        <translation>カーソル A</translation>
    </message>
    <message>
        <source>Cursor B</source>
        <translation>カーソル B</translation>
    </message>
    <message>
        <source>A: %1, %2
B: %3, %4
Δx = %5, Δy = %6</source>
        <translation>A: %1, %2
B: %3, %4
Δx = %5, Δy = %6</translation>
    </message>
    <message>
        <source>
1/Δx = %1</source>
        <translation>
1/Δx = %1</translation>
    </message>
    <message>
        <source>
Δx = %1</source>
        <translation>
Δx = %1</translation>
    </message>
    <message>
        <source>
B/A = %1</source>
        <translation>
B/A = %1</translation>
    </message>
    <message>
        <source>Speed cursor</source>
        <translation>回転数カーソル</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ShaftLoadView</name>
    <message>
        <source>Vibratory torque [N m]</source>
        <translation>振動トルク [N m]</translation>
    </message>
    <message>
        <source>Nominal shear stress [MPa]</source>
        <translation>公称せん断応力 [MPa]</translation>
    </message>
    <message>
        <source>Shaft vibratory torque</source>
        <translation>軸の振動トルク</translation>
    </message>
    <message>
        <source>Shaft nominal shear stress</source>
        <translation>軸の公称せん断応力</translation>
    </message>
    <message>
        <source>No shaft of the model has a diameter: no nominal shear stress.</source>
        <translation>モデルのどの軸にも直径がないため、公称せん断応力は求められません。</translation>
    </message>
    <message>
        <source>Engine speed [%1]</source>
        <translation>エンジン回転速度 [%1]</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::ShaftModelTableModel</name>
    <message>
        <source>Damper ring</source>
        <translation>ダンパリング</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>ステーション</translation>
    </message>
    <message>
        <source>Inertia [kg m²]</source>
        <translation>慣性モーメント [kg m²]</translation>
    </message>
    <message>
        <source>Absolute damping [N m s/rad]</source>
        <translation>絶対減衰 [N m s/rad]</translation>
    </message>
    <message>
        <source>Stiffness to next [N m/rad]</source>
        <translation>次ステーションへの剛性 [N m/rad]</translation>
    </message>
    <message>
        <source>Relative damping to next [N m s/rad]</source>
        <translation>次ステーションへの相対減衰 [N m s/rad]</translation>
    </message>
    <message>
        <source>Damper between ring and casing: the complex spring k + jωc (constants)</source>
        <translation>慣性リングとケーシングの間のダンパ: 複素ばね k + jωc（定数）</translation>
    </message>
    <message>
        <source>Damper between ring and casing: the complex spring k + jωc of the fluid law, shown at %1 %2 (first natural frequency with the ring locked). Editing k or c replaces the frequency-dependent law by these constants; Undo restores it.</source>
        <translation>慣性リングとケーシングの間のダンパ: 封入油の特性による複素ばね k + jωc を %1 %2（リング固定時の 1 次固有振動数）で表示しています。k または c を編集すると、周波数依存の特性がこの定数に置き換わります。元に戻すで復元できます。</translation>
    </message>
</context>
<context>
    <name>torsion::widgets::WaveformView</name>
    <message>
        <source>Casing</source>
        <translation>ケーシング</translation>
    </message>
    <message>
        <source>Inertia ring</source>
        <translation>慣性リング</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>リング</translation>
    </message>
    <message>
        <source>Crank angle [deg]</source>
        <translation>クランク角 [deg]</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>時間 [s]</translation>
    </message>
    <message>
        <source>Casing (cycle mean removed)</source>
        <translation>ケーシング（サイクル平均を除去）</translation>
    </message>
    <message>
        <source>Inertia ring (cycle mean removed)</source>
        <translation>慣性リング（サイクル平均を除去）</translation>
    </message>
    <message>
        <source>φ casing [%1]</source>
        <translation>φ ケーシング [%1]</translation>
    </message>
    <message>
        <source>φ ring [%1]</source>
        <translation>φ リング [%1]</translation>
    </message>
</context>
<context>
    <name>widgets</name>
    <message>
        <source>Choose a run in the browser.</source>
        <translation>ブラウザでランを選んでください。</translation>
    </message>
    <message>
        <source>Analyse the campaign (Analysis &gt; Analyse campaign) first: the computed curve uses this run&apos;s identified k, c.</source>
        <translation>先にキャンペーンを解析してください（解析 &gt; キャンペーンを解析）。計算曲線はこのランで同定した k、c を使います。</translation>
    </message>
    <message>
        <source>This run has no well-conditioned k, c near a natural frequency and its fluid has no law: there is no damper to compute with.</source>
        <translation>このランには固有振動数付近の良条件の k、c がなく、流体則もありません。計算に使うダンパがありません。</translation>
    </message>
    <message>
        <source>The shaft-line model has no engine data or no damper: nothing to compute.</source>
        <translation>軸系モデルにエンジンデータまたはダンパがありません。計算できません。</translation>
    </message>
    <message>
        <source>inertia ring</source>
        <translation>慣性リング</translation>
    </message>
    <message>
        <source>the fluid law of %1</source>
        <translation>%1 の流体則</translation>
    </message>
    <message>
        <source>k = %1 N m/rad, c = %2 N m s/rad</source>
        <translation>k = %1 N m/rad、c = %2 N m s/rad</translation>
    </message>
    <message>
        <source>order %1 alone, with this run&apos;s damper</source>
        <translation>%1 次のみ、このランのダンパで計算</translation>
    </message>
</context>
</TS>
