#!/usr/bin/env python3
"""Fills translations/torsionbench_ja.ts from the table below (run after lupdate).

The table is the Japanese catalogue's source of truth: keys are English source texts exactly as
in tr(), values the Japanese translation. A source text missing here is reported and left
unfinished, so `lupdate` + this script show at once what still needs translating.
"""
import re
import sys
import html
from pathlib import Path

JA = {
    # main / command line
    "Torsional-vibration workbench for viscous dampers": "粘性ダンパのためのねじり振動ワークベンチ",
    "Print the versions of TorsionBench and its libraries.": "TorsionBench と使用ライブラリのバージョンを表示します。",
    "Render every figure into DIR and exit.": "すべての図を DIR に出力して終了します。",
    "Campaign file to open.": "開くキャンペーンファイル。",
    "Use the demo campaign.": "デモキャンペーンを使用します。",
    "Figure formats, comma separated (png,svg,pdf).": "図の形式（カンマ区切り: png,svg,pdf）。",
    "PNG resolution.": "PNG の解像度。",
    "Figure size: single (90 mm) or double (190 mm).": "図の大きさ: single（90 mm）または double（190 mm）。",
    "Campaign or run to open.": "開くキャンペーンまたは計測ラン。",
    # commands
    "Include %1": "%1 を含める",
    "Exclude %1": "%1 を除外",
    "Edit notes of %1": "%1 のメモを編集",
    "Set viscosity of %1": "%1 の粘度を設定",
    "Set ring inertia of %1": "%1 のリング慣性モーメントを設定",
    "Set %1 of %2": "%2 の %1 を設定",
    # core adapters
    "order %1 peak (model)": "%1 次のピーク（モデル）",
    "the ring is nearly locked to the casing (amplitude ratio close to 1, small phase lag): D = 1 - 2M cos θ + M² is small, so k and c react strongly to small amplitude and phase errors":
        "慣性リングがケーシングとほぼ一体に動いています（振幅比が 1 に近く、位相遅れが小さい）。D = 1 - 2M cos θ + M² が小さいため、k と c は振幅・位相のわずかな誤差に大きく影響されます",
    "M = %1, θ = %2°: the ring is nearly locked to the casing, so k and c are very sensitive to amplitude and phase errors":
        "M = %1, θ = %2°: 慣性リングがケーシングとほぼ一体に動いているため、k と c は振幅・位相の誤差に非常に敏感です",
    # browser
    "Peripheral-gap series (P)": "周方向すきまシリーズ（P）",
    "Lateral-gap series (L)": "側面すきまシリーズ（L）",
    "Standard damper (S)": "標準ダンパ（S）",
    "Campaign": "キャンペーン",
    "Run": "ラン",
    "Ring": "リング",
    "Fluid": "封入油",
    "ν [m²/s]": "ν [m²/s]",
    "k [N m/rad]": "k [N m/rad]",
    "c [N m s/rad]": "c [N m s/rad]",
    "Status": "状態",
    "Fluid %1 (%2 m²/s)": "封入油 %1（%2 m²/s）",
    "analysed (%1 points)": "解析済み（%1 点）",
    "not analysed": "未解析",
    "excluded": "除外",
    # log
    "Messages": "メッセージ",
    "error": "エラー",
    "warning": "警告",
    "info": "情報",
    # main window
    "Cancel": "中止",
    "Stop the running analysis": "実行中の解析を中止します",
    "Demo campaign ready: %1": "デモキャンペーンの準備ができました: %1",
    "Cannot create the demo campaign: %1": "デモキャンペーンを作成できません: %1",
    "Demo generation cancelled": "デモの生成を中止しました",
    "Analysing %p %": "解析中 %p %",
    "analysed": "解析済み",
    "%1: %2": "%1: %2",
    "Campaign analysed: %1 runs in %2 s, %3 failed": "キャンペーン解析完了: %1 ラン、%2 秒、失敗 %3 件",
    "Campaign analysis failed: %1": "キャンペーン解析に失敗しました: %1",
    "Campaign analysis cancelled": "キャンペーン解析を中止しました",
    "&File": "ファイル(&F)",
    "&Open campaign or run...": "キャンペーン／ランを開く(&O)...",
    "Open campaign or run": "キャンペーン／ランを開く",
    "Campaigns and runs (*.json *.csv *.mat);;Campaign files (*.json);;Run files (*.csv *.mat);;All files (*)":
        "キャンペーンとラン (*.json *.csv *.mat);;キャンペーンファイル (*.json);;ランファイル (*.csv *.mat);;すべてのファイル (*)",
    "Open &demo campaign": "デモキャンペーンを開く(&D)",
    "Open &recent": "最近使ったファイル(&R)",
    "Save campaign &as...": "キャンペーンに名前を付けて保存(&A)...",
    "&Export figure...": "図をエクスポート(&E)...",
    "Ctrl+E": "Ctrl+E",
    "Export figure &data (CSV)...": "図のデータをエクスポート（CSV）(&D)...",
    "Export &all figures...": "すべての図をエクスポート(&A)...",
    "&Copy figure": "図をコピー(&C)",
    "&Quit": "終了(&Q)",
    "&Edit": "編集(&E)",
    "&Undo": "元に戻す(&U)",
    "&Redo": "やり直し(&R)",
    "&Analysis": "解析(&A)",
    "&Analyse campaign": "キャンペーンを解析(&A)",
    "F5": "F5",
    "&Cancel": "中止(&C)",
    "Esc": "Esc",
    "&View": "表示(&V)",
    "&Settings": "設定(&S)",
    "&Language": "言語(&L)",
    "System default": "システムの既定",
    "Language": "言語",
    "The language changes when TorsionBench is restarted.": "言語は TorsionBench の再起動後に切り替わります。",
    "Figure &size": "図の大きさ(&S)",
    "Single column (90 mm)": "1 段組（90 mm）",
    "Double column (190 mm)": "2 段組（190 mm）",
    "Figure &resolution...": "図の解像度(&R)...",
    "Figure resolution": "図の解像度",
    "PNG resolution [dpi]:": "PNG の解像度 [dpi]:",
    "&Help": "ヘルプ(&H)",
    "&About TorsionBench": "TorsionBench について(&A)",
    "About TorsionBench": "TorsionBench について",
    "<b>TorsionBench %1</b><p>Torsional-vibration workbench for viscous crankshaft dampers measured by the two-point method.</p><p>The demo campaign is synthetic data generated from the paper's test matrix (Kodama &amp; Honda 2018).</p>":
        "<b>TorsionBench %1</b><p>2 点同時計測法で計測したクランク軸用粘性ダンパのためのねじり振動ワークベンチ。</p><p>デモキャンペーンは論文の試験マトリクス（Kodama &amp; Honda 2018）から生成した合成データです。</p>",
    "no campaign": "キャンペーンなし",
    " (synthetic demo data)": "（合成デモデータ）",
    "%1%2%3[*] - TorsionBench": "%1%2%3[*] - TorsionBench",
    "Preparing the demo campaign...": "デモキャンペーンを準備しています...",
    "Opening the demo campaign in %1": "%1 のデモキャンペーンを開いています",
    "Generating demo %1/%2": "デモを生成中 %1/%2",
    "Cannot open file": "ファイルを開けません",
    "Opened %1 (%2 runs)": "%1 を開きました（%2 ラン）",
    "No model lines in the Campbell diagram: %1": "キャンベル線図にモデルの線を描けません: %1",
    "Open a campaign to analyse it": "解析するにはキャンペーンを開いてください",
    "Analysing...": "解析中...",
    "Export figure": "図をエクスポート",
    "PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)": "PNG 画像 (*.png);;SVG ベクター画像 (*.svg);;PDF 文書 (*.pdf)",
    "Exported %1": "%1 をエクスポートしました",
    "Export failed": "エクスポートに失敗しました",
    "Export figure data": "図のデータをエクスポート",
    "CSV (*.csv)": "CSV (*.csv)",
    "Export all figures to": "すべての図のエクスポート先",
    "Exported %1 figures to %2": "%1 枚の図を %2 にエクスポートしました",
    "Figure copied to the clipboard (image and CSV data)": "図をクリップボードにコピーしました（画像と CSV データ）",
    "Save campaign": "キャンペーンを保存",
    "Campaign files (*.json)": "キャンペーンファイル (*.json)",
    "Cannot save": "保存できません",
    "Unsaved changes": "未保存の変更",
    # model dock
    "Shaft-line model": "軸系モデル",
    # plot area
    "x-axis:": "横軸:",
    "Time [s]": "時間 [s]",
    "Crank angle [deg]": "クランク角 [deg]",
    "Waveform": "波形",
    "Show phase": "位相を表示",
    "Order spectrum": "次数スペクトル",
    "Orders:": "次数:",
    "Major orders (3, 4.5, 6, 7.5, 9)": "主要次数（3, 4.5, 6, 7.5, 9）",
    "Orders 4.5-9 (first mode)": "4.5～9 次（1 次モード）",
    "All orders": "全次数",
    "Show ring": "リングを表示",
    "Order tracks": "次数トラック",
    "Order map": "次数マップ",
    "Campbell diagram": "キャンベル線図",
    "Fig. 3: amplitude, P series": "図 3: 振幅、P シリーズ",
    "Fig. 4: amplitude, L series": "図 4: 振幅、L シリーズ",
    "k vs frequency near resonance, No.03-L": "共振付近の k と周波数、No.03-L",
    "Fig. 5: k vs frequency": "図 5: k と周波数",
    "c vs viscosity, P series": "c と粘度、P シリーズ",
    "Fig. 6: c vs viscosity (P)": "図 6: c と粘度（P）",
    "k vs viscosity, every ring": "k と粘度、全リング",
    "Fig. 7: k vs viscosity": "図 7: k と粘度",
    "c vs viscosity, every ring": "c と粘度、全リング",
    "Fig. 8: c vs viscosity": "図 8: c と粘度",
    "Series:": "シリーズ:",
    "Peripheral gap (P)": "周方向すきま（P）",
    "Lateral gap (L)": "側面すきま（L）",
    "All rings": "全リング",
    "Viscosity:": "粘度:",
    "Order:": "次数:",
    "All": "すべて",
    "%1 m²/s": "%1 m²/s",
    "%1 at %2 r/min": "%1（%2 r/min）",
    "Order map, casing: %1": "次数マップ、ケーシング: %1",
    "Campbell diagram, casing: %1": "キャンベル線図、ケーシング: %1",
    # properties dock
    "Run properties": "ランのプロパティ",
    "Included in the campaign analysis": "キャンペーン解析に含める",
    "from the fluid catalogue": "封入油カタログの値",
    "from the run file / ring catalogue": "ランファイル／リングカタログの値",
    "File:": "ファイル:",
    "Ring:": "リング:",
    "Fluid:": "封入油:",
    "Viscosity ν [m²/s]:": "動粘度 ν [m²/s]:",
    "Ring inertia I [kg m²]:": "リング慣性モーメント I [kg m²]:",
    "Notes:": "メモ:",
    "Identified:": "同定結果:",
    "k = %1 N m/rad\nc = %2 N m s/rad\nfit RMS %3 %": "k = %1 N m/rad\nc = %2 N m s/rad\n適合 RMS %3 %",
    "k = %1 ± %2 N m/rad\nc = %3 ± %4 N m s/rad\nfit RMS %5 %": "k = %1 ± %2 N m/rad\nc = %3 ± %4 N m s/rad\n適合 RMS %5 %",
    # settings dock
    "Analysis settings": "解析設定",
    "Engine orders identified per block, e.g. 4.5, 6, 7.5, 9": "ブロックごとに同定するエンジン次数（例: 4.5, 6, 7.5, 9）",
    " rev": " 回転",
    " Hz": " Hz",
    "all points": "全点",
    "Logarithmic colour scale": "対数カラースケール",
    "Analyse campaign": "キャンペーンを解析",
    "Block length:": "ブロック長:",
    "Block overlap:": "ブロックの重なり:",
    "Band around f₁:": "f₁ 周辺の帯域:",
    # widgets
    "order %1": "%1 次",
    "all orders": "全次数",
    "Engine speed [r/min]": "エンジン回転速度 [r/min]",
    "Casing amplitude, %1 [rad]": "ケーシング振幅、%1 [rad]",
    ", %1 m²/s": "、%1 m²/s",
    "%1 measured": "%1 計測",
    "%1 computed": "%1 計算",
    "peripheral-gap series": "周方向すきまシリーズ",
    "lateral-gap series": "側面すきまシリーズ",
    "all rings": "全リング",
    "%1, %2 m²/s": "%1、%2 m²/s",
    "Frequency [Hz]": "周波数 [Hz]",
    "Kinematic viscosity [m²/s]": "動粘度 [m²/s]",
    "Torsional stiffness k [N m/rad]": "ねじり剛性 k [N m/rad]",
    "Torsional damping c [N m s/rad]": "ねじり減衰係数 c [N m s/rad]",
    "%1 ±1σ": "%1 ±1σ",
    "ill-conditioned ±1σ": "悪条件 ±1σ",
    "ill-conditioned (see tooltip)": "悪条件（ツールチップ参照）",
    "<b>%1</b> (series %2), ν = %3 m²/s<br>order %4, f = %5 Hz, N = %6 r/min<br>k = %7 ± %8 N m/rad<br>c = %9 ± %10 N m s/rad":
        "<b>%1</b>（シリーズ %2）、ν = %3 m²/s<br>%4 次、f = %5 Hz、N = %6 r/min<br>k = %7 ± %8 N m/rad<br>c = %9 ± %10 N m s/rad",
    "<br><font color='#c00000'><b>Ill-conditioned:</b> %1</font>": "<br><font color='#c00000'><b>悪条件:</b> %1</font>",
    "the ring is nearly locked to the casing, so k and c are very sensitive to small amplitude and phase errors":
        "慣性リングがケーシングとほぼ一体に動いているため、k と c は振幅・位相のわずかな誤差に非常に敏感です",
    "Mode shapes": "固有モード形",
    "Station": "ステーション",
    "Relative amplitude [-]": "相対振幅 [-]",
    "Receptance at the pulley": "プーリ位置のレセプタンス",
    "|Θ/T| [rad/(N m)]": "|Θ/T| [rad/(N m)]",
    "Mode %1: %2 Hz": "%1 次モード: %2 Hz",
    "Pulley receptance": "プーリのレセプタンス",
    "Engine order [-]": "エンジン次数 [-]",
    "Amplitude": "振幅",
    "Amplitude [%1]": "振幅 [%1]",
    "Order %1": "%1 次",
    "%1 r/min": "%1 r/min",
    "Speed %1 r/min, %2 %3, amplitude %4 %5": "回転速度 %1 r/min、%2 %3、振幅 %4 %5",
    "order": "次数",
    "frequency": "周波数",
    "%1 Hz": "%1 Hz",
    "Amplitude [rad]": "振幅 [rad]",
    "Phase [deg]": "位相 [deg]",
    "Casing": "ケーシング",
    "Ring": "リング",
    "Casing phase": "ケーシング位相",
    "Ring phase": "リング位相",
    "Order %1 casing": "%1 次 ケーシング",
    "Order %1 ring": "%1 次 リング",
    "Damper ring": "ダンパリング",
    "Inertia [kg m²]": "慣性モーメント [kg m²]",
    "Absolute damping [N m s/rad]": "絶対減衰 [N m s/rad]",
    "Stiffness to next [N m/rad]": "次ステーションへの剛性 [N m/rad]",
    "Relative damping to next [N m s/rad]": "次ステーションへの相対減衰 [N m s/rad]",
    "Inertia ring": "慣性リング",
    "Casing displacement [rad]": "ケーシングねじれ角 [rad]",
    "Ring displacement [rad]": "リングねじれ角 [rad]",
    "%1, %2 (markers measured, lines computed)": "%1、%2（記号: 計測、線: 計算）",
    "Casing amplitude [rad]": "ケーシング振幅 [rad]",
    "solid with markers: casing, dashed: ring": "実線と記号: ケーシング、破線: リング",
    "φ casing [rad]": "φ ケーシング [rad]",
    "Casing (cycle mean removed)": "ケーシング（サイクル平均を除去）",
    "Mode %1: damper ring": "モード %1: ダンパ慣性リング",
    "Damper between ring and casing: the complex spring k + jωc (constants)":
        "慣性リングとケーシングの間のダンパ: 複素ばね k + jωc（定数）",
    "Damper between ring and casing: the complex spring k + jωc of the fluid law, shown at %1 Hz (first natural frequency with the ring locked). Editing k or c replaces the frequency-dependent law by these constants; Undo restores it.":
        "慣性リングとケーシングの間のダンパ: 封入油の特性による複素ばね k + jωc を %1 Hz（リング固定時の 1 次固有振動数）で表示しています。k または c を編集すると、周波数依存の特性がこの定数に置き換わります。元に戻すで復元できます。",
    "damper ring": "ダンパ慣性リング",
    "ring": "リング",
    "Inertia ring (cycle mean removed)": "慣性リング（サイクル平均を除去）",
    "φ ring [rad]": "φ リング [rad]",
    "f%1 = %2 Hz": "f%1 = %2 Hz",
    # saving, autosave, recovery, lock, large files
    "&Save campaign": "キャンペーンを保存(&S)",
    "&Autosave interval...": "自動保存の間隔(&A)...",
    "Autosave": "自動保存",
    "Autosave edited campaigns every [s] (0 = off):": "編集中のキャンペーンを自動保存する間隔 [s]（0 = しない）:",
    "Ask before loading &large files...": "大きなファイルの読み込み前に確認(&L)...",
    "Large files": "大きなファイル",
    "Ask before loading files larger than [MiB] (0 = never):": "読み込み前に確認するファイルの大きさ [MiB]（0 = 確認しない）:",
    " (read-only)": "（読み取り専用）",
    "Loading %1 cancelled": "%1 の読み込みを中止しました",
    "Opening %1 cancelled": "%1 を開くのを中止しました",
    "Recover unsaved changes": "未保存の変更の復元",
    "%1 has unsaved changes autosaved on %2 (TorsionBench was not closed normally). Restore them?":
        "%1 には %2 に自動保存された未保存の変更があります（TorsionBench が正常に終了しませんでした）。復元しますか？",
    "Cannot restore the autosave %1: %2. The saved file is opened instead.":
        "自動保存 %1 を復元できません: %2。保存済みのファイルを開きます。",
    "Autosaved changes of %1 discarded": "%1 の自動保存された変更を破棄しました",
    "Unsaved changes of %1 restored from its autosave; save to keep them":
        "%1 の未保存の変更を自動保存から復元しました。残すには保存してください",
    "%1 is being edited by another running TorsionBench (%2). It is opened read-only: edits are disabled and nothing is autosaved. Use \"Save campaign as\" to keep a copy under another name.":
        "%1 は実行中の別の TorsionBench（%2）で編集中です。読み取り専用で開きました。編集と自動保存は無効です。コピーを残すには「キャンペーンに名前を付けて保存」を使ってください。",
    "The folder of %1 is not writable (%2). The campaign is opened read-only: edits are disabled and nothing is autosaved. Use \"Save campaign as\" to keep a copy elsewhere.":
        "%1 のフォルダに書き込めません（%2）。キャンペーンを読み取り専用で開きました。編集と自動保存は無効です。コピーを残すには「キャンペーンに名前を付けて保存」で別の場所に保存してください。",
    "Campaign opened read-only": "キャンペーンを読み取り専用で開きました",
    "%1 (%2 MiB)": "%1（%2 MiB）",
    "Large file": "大きなファイル",
    "Files larger than %1 MiB (%2 MiB in all):\n%3\n\nLoading them can take long and use much memory. Load anyway?":
        "%1 MiB を超えるファイルがあります（合計 %2 MiB）:\n%3\n\n読み込みには時間と多くのメモリが必要になることがあります。読み込みますか？",
    "Autosave failed: %1": "自動保存に失敗しました: %1",
    "Unsaved changes autosaved to %1": "未保存の変更を %1 に自動保存しました",
    "The campaign \"%1\" has unsaved changes. Save them before closing it?":
        "キャンペーン「%1」に未保存の変更があります。閉じる前に保存しますか？",
    "Unsaved changes of %1 discarded": "%1 の未保存の変更を破棄しました",
    "The demo campaign is regenerated data and may be replaced when TorsionBench is updated. Save your changes under another name.":
        "デモキャンペーンは再生成されるデータで、TorsionBench の更新時に置き換えられることがあります。変更は別の名前で保存してください。",
    "Cannot save to %1: it is being edited by another running TorsionBench (%2).":
        "%1 に保存できません: 実行中の別の TorsionBench（%2）で編集中です。",
    "Saved %1": "%1 を保存しました",
}


def main(path: Path) -> int:
    text = path.read_text(encoding="utf-8")
    missing = []

    def fill(m: re.Match) -> str:
        source_xml = m.group(1)
        source = html.unescape(source_xml)
        if source not in JA:
            missing.append(source)
            return m.group(0)
        target = html.escape(JA[source], quote=False).replace("'", "&apos;")
        return f"<source>{source_xml}</source>\n        <translation>{target}</translation>"

    text = re.sub(r"<source>(.*?)</source>\s*<translation[^>]*>.*?</translation>", fill, text,
                  flags=re.S)
    path.write_text(text, encoding="utf-8")
    for s in missing:
        print("untranslated:", s, file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else
                       Path(__file__).with_name("torsionbench_ja.ts"))))
