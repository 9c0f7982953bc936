package ua.lab4.gles.engine.check

import java.util.Locale

/**
 * A [DeviceCheckResult] as rows of text ([CheckWords] in the front end's language): the verdict first, the tolerance,
 * one row per case, its verdict first (on a phone's first screenful); then the device, the frame costs, the times. Each row is one sentence that
 * labels its own figures, so it needs no columns: `./lab4 check` prints the rows a line each ([text]), the app's
 * result screen shows each in its own view, wrapping at any width and font size, and TalkBack reads it as one
 * sentence. An empty row separates the parts. Numbers with a decimal point in every language.
 */
public object CheckTable {
    /** The [rows], one a line, ending with a newline. */
    public fun text(r: DeviceCheckResult, words: CheckWords = CheckWords.ENGLISH): String =
        rows(r, words).joinToString("\n", postfix = "\n")

    /** The rows in [words]' language, "" between the parts. */
    public fun rows(r: DeviceCheckResult, words: CheckWords): List<String> {
        val rows = ArrayList<String>()
        rows += "${words.verdict}: ${r.verdict.name}"
        r.error?.let { rows += "${words.stopped}: $it" }
        rows += words.tolerance(CheckTolerance.WITHIN, pct(CheckTolerance.MIN_SHARE), CheckTolerance.MAX)
        rows += ""
        for (c in r.cases) rows += words.caseRow(c, pct(c.withinShare))
        rows += ""
        val d = r.device
        rows += "${words.device}: ${d.maker} ${d.model}".trim()
        rows += "${words.system}: ${d.system}"
        rows += "GPU: ${r.gl.renderer} (${r.gl.vendor})"
        rows += "GL: ${r.gl.version}"
        rows += "GLSL: ${r.gl.glsl}"
        if (d.surfaceWidth > 0) {
            val density = if (d.density > 0f) ", ${fixed(d.density.toDouble(), 2)} px/dp" else ""
            rows += "${words.surface}: ${d.surfaceWidth}×${d.surfaceHeight}$density"
        }
        if (d.eglConfig.isNotEmpty()) rows += "EGL: ${d.eglConfig}"
        if (r.costs.isNotEmpty()) {
            rows += ""
            rows += words.frameCost("${r.costs[0].width}×${r.costs[0].height}")
            for (c in r.costs) rows += "${words.caseName(c.mode)}: ${fixed(c.medianMs, 2)} / ${fixed(c.p95Ms, 2)}"
        }
        rows += ""
        val ms = words.ms
        rows += "${words.warmUp}: ${fixed(r.warmUpMs, 0)} $ms; ${words.checkTime}: ${fixed(r.checkMs, 0)} $ms"
        d.firstFrameMs?.let { rows += "${words.firstFrame}: ${fixed(it, 0)} $ms" }
        return rows
    }

    private fun fixed(x: Double, decimals: Int) =
        if (x.isFinite()) String.format(Locale.ROOT, "%.${decimals}f", x) else "?"

    private fun pct(x: Double) = String.format(Locale.ROOT, "%.1f%%", x * PERCENT)

    private const val PERCENT = 100.0
}
