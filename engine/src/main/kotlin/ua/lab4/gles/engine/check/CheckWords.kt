package ua.lab4.gles.engine.check

import ua.lab4.gles.engine.scene.Mode

/**
 * The words of [CheckTable] in one language: [UKRAINIAN] (the app in Ukrainian) or [ENGLISH]. The formats take
 * their figures in the order [tolerance] and [caseRow] pass them (`%n$` positions, so a language may reorder).
 */
@Suppress("LongParameterList")
public class CheckWords private constructor(
    internal val verdict: String,
    internal val stopped: String,
    internal val device: String,
    internal val system: String,
    internal val surface: String,
    private val toleranceText: String,
    private val caseRowText: String,
    private val frameCostText: String,
    internal val warmUp: String,
    internal val checkTime: String,
    internal val firstFrame: String,
    internal val ms: String,
    private val caseNames: List<String>
) {
    internal fun tolerance(within: Int, share: String, max: Int) = String.format(toleranceText, within, share, max)

    /** One case as a sentence, its verdict first. */
    internal fun caseRow(c: CaseResult, share: String) = String.format(
        caseRowText,
        c.verdict.name,
        caseName(c.case),
        c.samples,
        c.maxDelta,
        share,
        CheckTolerance.WITHIN
    )

    internal fun frameCost(size: String) = String.format(frameCostText, size, ms)

    /** [c]'s name in this language (the table's cases; the report's too). */
    public fun caseName(c: CheckCase): String = caseNames[c.ordinal]
    internal fun caseName(m: Mode) = caseNames[CheckCase.entries.first { it.mode == m }.ordinal]

    public companion object {
        /** The modes keep the assignment's names in both languages, as the app's menu does. */
        private val MODES = listOf("Diffuse", "Specular", "Pyramid", "Nine Cubes")

        public val ENGLISH: CheckWords = CheckWords(
            "Device check", "Stopped", "Device", "System", "Surface",
            "Tolerance: |Δ| ≤ %d/255 at ≥ %s, max ≤ %d/255",
            "%1\$s  %2\$s: %3\$d points, max |Δ| %4\$d/255, %5\$s within %6\$d/255",
            "GPU frame at %s, %s (median / p95):", "Warm-up", "check", "App's first frame", "ms",
            MODES + listOf("Blinn-Phong", "Per vertex", "Ambient out F", "Two lights")
        )

        public val UKRAINIAN: CheckWords = CheckWords(
            "Перевірка пристрою", "Зупинено", "Пристрій", "Система", "Поверхня",
            "Допуск: |Δ| ≤ %d/255 у ≥ %s точок, max ≤ %d/255",
            "%1\$s  %2\$s: точок %3\$d, max |Δ| %4\$d/255, у межах %6\$d/255 — %5\$s",
            "Кадр GPU на %s, %s (медіана / p95):", "Прогрів", "перевірка", "Перший кадр застосунку", "мс",
            MODES + listOf("Блінн – Фонг", "Повершинно", "Фонова поза F", "Два світла")
        )
    }
}
