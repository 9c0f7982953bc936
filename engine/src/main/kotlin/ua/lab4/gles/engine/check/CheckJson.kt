package ua.lab4.gles.engine.check

import java.util.Locale
import ua.lab4.gles.engine.scene.JsonText

/**
 * The one JSON of a [DeviceCheckResult] (`device-check-<n>.json`, written by the app and by `./lab4 check`, read by
 * the report): keys always in the same order, two spaces an indent level, times in ms with 2 decimals, shares with 4,
 * a non-finite number as null, strings escaped as JSON wants. [FORMAT] names the shape; a reader checks it.
 * One small writer for every field (no per-field code beyond the call): what keeps the release APK small.
 */
internal object CheckJson {
    const val FORMAT = "lab4-device-check/1"

    fun encode(r: DeviceCheckResult): String {
        val d = r.device
        val g = r.gl
        val out = JsonOut()
        out.open(null, '{')
        out.put("format", str(FORMAT)).put("verdict", str(r.verdict.name)).put("error", str(r.error))
        out.open("device", '{').put("maker", str(d.maker)).put("model", str(d.model)).put("system", str(d.system))
            .put("surface", pair(d.surfaceWidth, d.surfaceHeight)).put("density", num(d.density.toDouble(), 2))
            .put("eglConfig", str(d.eglConfig)).put("firstFrameMs", num(d.firstFrameMs ?: Double.NaN, 2)).close('}')
        out.open("gl", '{').put("vendor", str(g.vendor)).put("renderer", str(g.renderer))
            .put("version", str(g.version)).put("glsl", str(g.glsl)).close('}')
        out.open("tolerance", '{').put("within", "${CheckTolerance.WITHIN}")
            .put("minShare", num(CheckTolerance.MIN_SHARE, 4)).put("max", "${CheckTolerance.MAX}").close('}')
        out.put("frame", pair(DeviceCheck.FRAME, DeviceCheck.FRAME))
            .put("warmUpMs", num(r.warmUpMs, 2)).put("checkMs", num(r.checkMs, 2))
        out.open("cases", '[')
        for (c in r.cases) {
            out.open(null, '{').put("case", str(c.case.key)).put("mode", str(c.case.mode.name))
                .put("samples", "${c.samples}").put("maxDelta", "${c.maxDelta}")
                .put("withinShare", num(c.withinShare, 4)).put("verdict", str(c.verdict.name))
                .put("error", str(c.error)).close('}')
        }
        out.close(']').open("frameCosts", '[')
        for (c in r.costs) {
            out.open(null, '{').put("mode", str(c.mode.name)).put("size", pair(c.width, c.height))
                .put("frames", "${c.frames}").put("medianMs", num(c.medianMs, 2)).put("p95Ms", num(c.p95Ms, 2))
                .close('}')
        }
        return out.close(']').close('}').text.append('\n').toString()
    }

    private fun pair(a: Int, b: Int) = "[$a, $b]"

    private fun num(x: Double, decimals: Int): String =
        if (x.isFinite()) String.format(Locale.ROOT, "%.${decimals}f", x) else "null"

    private fun str(s: String?): String = JsonText.quoted(s)

    /**
     * Writes pretty JSON as it goes: each value on its own line at its depth, a comma before every value but a
     * container's first; an empty container stays on one line (`[]`).
     */
    private class JsonOut {
        val text = StringBuilder()
        private var depth = 0
        private var empty = true

        fun open(key: String?, bracket: Char): JsonOut {
            put(key, bracket.toString())
            depth++
            empty = true
            return this
        }

        fun close(bracket: Char): JsonOut {
            depth--
            if (!empty) newLine()
            text.append(bracket)
            empty = false
            return this
        }

        fun put(key: String?, value: String): JsonOut {
            if (depth > 0) {
                if (!empty) text.append(',')
                newLine()
            }
            if (key != null) text.append(str(key)).append(": ")
            text.append(value)
            empty = false
            return this
        }

        private fun newLine() {
            text.append('\n')
            repeat(depth) { text.append("  ") }
        }
    }
}
