package ua.lab4.gles.desktop.bench

import java.util.Locale
import org.lwjgl.opengles.GLES30
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.desktop.gl.withGlesDriver
import ua.lab4.gles.engine.scene.Mode

/** One switch's figures in one mode: the steady frame before and after it, and the first frame after it. */
internal data class SwitchFigure(
    val glCallsPerFrame: Int,
    val bytesPerFrame: Long,
    val defaultMs: Double,
    val steadyMs: Double,
    val firstMs: Double
) {
    /** The first frame after the switch against the steady frame after it. */
    val firstRatio: Double get() = firstMs / steadyMs
}

/**
 * Every [BenchSwitch] in every mode it applies to, [FIRST_RUNS] times, each on a fresh context (its
 * surface-creation warm-up done): [BenchRequest.frames] untimed frames (a fresh llvmpipe context's first few dozen
 * frames are slower, which would make the frame after the switch look slower for no reason of its own), as many
 * timed steady frames of the mode's defaults, the switch, its first frame, then as many steady frames; the medians
 * over all runs (one first frame is one sample, and llvmpipe on a busy machine varies by half a millisecond from
 * frame to frame), the GL calls of one steady frame after it (a counting context) and its bytes per frame.
 * glFinish after every frame.
 */
internal fun switchFigures(o: BenchRequest): Map<Mode, Map<BenchSwitch, SwitchFigure>> =
    Mode.entries.associateWith { mode ->
        BenchSwitch.entries.mapNotNull { s -> withGlesDriver("bench") { figure(o, mode, s) }?.let { s to it } }.toMap()
    }

private fun figure(o: BenchRequest, mode: Mode, switch: BenchSwitch): SwitchFigure? {
    val calls = HeadlessRenderer(64, 128, checked = false, counting = true).use { r ->
        r.draw(mode, 0f)
        if (!switch.prepare(r.lab) || !switch.flip(r.lab)) return null
        repeat(3) { r.draw(mode, 0.5f + it / 60f) }
        r.counter!!.reset()
        r.draw(mode, 0.5f + 3 / 60f)
        r.counter.calls
    }
    val runs = List(FIRST_RUNS) { timedRun(o, mode, switch) }
    val bytes = HeadlessRenderer(o.width, o.height, checked = false).use { r ->
        r.draw(mode, 0f)
        check(switch.prepare(r.lab) && switch.flip(r.lab)) { "bench: $switch changed nothing in $mode" }
        FrameAllocation.bytesPerFrame(o.frames) { r.draw(mode, 4f + it / 60f).also { GLES30.glFinish() } }
    }
    return SwitchFigure(
        calls,
        bytes,
        median(runs.flatMap { it.before.asList() }.toDoubleArray()),
        median(runs.flatMap { it.after.asList() }.toDoubleArray()),
        median(runs.map { it.first }.toDoubleArray())
    )
}

/** Fresh contexts a switch is timed on: its first frame is the median of as many samples. */
internal const val FIRST_RUNS = 3

/** One fresh context's frames: steady before the switch, the first after it, steady after it. */
private class TimedRun(val before: DoubleArray, val first: Double, val after: DoubleArray)

private fun timedRun(o: BenchRequest, mode: Mode, switch: BenchSwitch): TimedRun =
    HeadlessRenderer(o.width, o.height, checked = false).use { r ->
        r.draw(mode, 0f)
        check(switch.prepare(r.lab)) { "bench: cannot prepare $switch in $mode" }
        repeat(o.frames) { f -> r.draw(mode, f / 60f) }
        val before = DoubleArray(o.frames) { f -> timed { r.draw(mode, 1f + f / 60f) } }
        check(switch.flip(r.lab)) { "bench: $switch changed nothing in $mode" }
        val first = timed { r.draw(mode, 2f) }
        TimedRun(before, first, DoubleArray(o.frames) { f -> timed { r.draw(mode, 2f + (f + 1) / 60f) } })
    }

/** The switches' table, after the modes' one. */
internal fun printSwitches(figures: Map<Mode, Map<BenchSwitch, SwitchFigure>>) {
    println(
        "# the first frame after each switch (median of $FIRST_RUNS fresh contexts), and the steady frame before " +
            "(default) and after it"
    )
    println(
        "%-11s %-21s %6s %7s %10s %9s %8s %7s".format(
            Locale.ROOT, "mode", "switch", "calls", "B/frame", "default ms", "after ms", "first ms", "first x"
        )
    )
    for ((mode, switches) in figures) {
        for ((s, f) in switches) {
            println(
                "%-11s %-21s %6d %7d %10.2f %9.2f %8.2f %7.2f".format(
                    Locale.ROOT, mode.name, s.label, f.glCallsPerFrame, f.bytesPerFrame, f.defaultMs, f.steadyMs,
                    f.firstMs, f.firstRatio
                )
            )
        }
    }
}

/** The switches' figures for the bench's JSON: mode → switch label → figures. */
internal fun switchesJson(figures: Map<Mode, Map<BenchSwitch, SwitchFigure>>): Map<String, Any> =
    figures.entries.associate { (mode, switches) ->
        mode.name to switches.entries.associate { (s, f) ->
            s.label to linkedMapOf(
                "glCallsPerFrame" to f.glCallsPerFrame,
                "bytesPerFrame" to f.bytesPerFrame,
                "defaultMs" to f.defaultMs,
                "steadyMs" to f.steadyMs,
                "firstMs" to f.firstMs,
                "firstRatio" to f.firstRatio
            )
        }
    }
