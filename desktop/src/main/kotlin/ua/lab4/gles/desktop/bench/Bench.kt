package ua.lab4.gles.desktop.bench

import com.google.gson.GsonBuilder
import java.io.File
import java.util.Locale
import org.lwjgl.opengles.GLES30
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.desktop.gl.LwjglGl
import ua.lab4.gles.desktop.gl.withGlesDriver
import ua.lab4.gles.engine.render.FullScreenPass
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * What `./lab4 bench` measures: frames of [width] × [height] pixels, [frames] steady frames a figure, JSON to [out].
 */
data class BenchRequest(
    val width: Int = HeadlessRenderer.PHONE_WIDTH,
    val height: Int = HeadlessRenderer.PHONE_HEIGHT,
    val frames: Int = 60,
    val out: File
) {
    init {
        require(width > 0 && height > 0) { "the frame size must be positive, got ${width}x$height" }
        require(frames in MIN_FRAMES..MAX_FRAMES) {
            "--frames wants a count from $MIN_FRAMES to $MAX_FRAMES, got $frames"
        }
    }

    companion object {
        const val MIN_FRAMES = 3
        const val MAX_FRAMES = 100_000
    }
}

/**
 * Per mode, headless on Mesa, glFinish after every frame: GL and draw calls of a steady frame, bytes allocated per
 * frame without and with the vector probe ([FrameAllocation]), steady ms (median, min, max), the first frame on a
 * fresh context (and its surface creation) and the first after a mode switch, each workbench switch's figures
 * ([switchFigures]: the first frame after it, the steady frame before and after), the frame against a [FullScreenPass] of the same shader
 * (fillBoundRatio) and all-highp against the shipped shaders (highpRatio). Prints the table and writes the JSON.
 */
fun runBench(o: BenchRequest) {
    val modes = linkedMapOf<String, Map<String, Any>>()
    var renderer = "?"
    for ((index, mode) in Mode.entries.withIndex()) {
        val first = withGlesDriver("bench") { firstFrames(o, mode, Mode.entries[(index + 1) % Mode.entries.size]) }
        val (calls, draws) = callCounts(o, mode)
        val steady = HeadlessRenderer(o.width, o.height, checked = false).use { r ->
            renderer = "${r.context.renderer}, ${r.context.version}"
            steadyFigures(r, o, mode)
        }
        modes[mode.name] = linkedMapOf(
            "glCallsPerFrame" to calls,
            "drawCallsPerFrame" to draws,
            "bytesPerFrame" to steady.bytesPerFrame,
            "bytesPerProbedFrame" to steady.bytesPerProbedFrame,
            "steadyMs" to mapOf("median" to steady.median, "min" to steady.min, "max" to steady.max),
            "surfaceCreatedMs" to first.created,
            "firstFrameMs" to first.first,
            "firstAfterSwitchMs" to first.afterSwitch,
            "fillBoundRatio" to steady.fillBoundRatio,
            "highpRatio" to steady.highpRatio
        )
    }
    val switches = switchFigures(o)
    printTable(o, renderer, modes)
    printSwitches(switches)
    o.out.absoluteFile.parentFile?.mkdirs()
    val json = mapOf(
        "size" to listOf(o.width, o.height),
        "renderer" to renderer,
        "frames" to o.frames,
        "modes" to modes,
        "switches" to switchesJson(switches)
    )
    o.out.writeText(GsonBuilder().setPrettyPrinting().create().toJson(json) + "\n")
    println("wrote ${o.out}")
}

/** Surface creation (the GL objects and the warm-up), a fresh context's first frame, the first after a switch. */
private class FirstFrames(val created: Double, val first: Double, val afterSwitch: Double)

/** [FirstFrames] of [mode] on a fresh context, the switch from [other]. */
private fun firstFrames(o: BenchRequest, mode: Mode, other: Mode): FirstFrames {
    val start = System.nanoTime()
    return HeadlessRenderer(o.width, o.height, checked = false).use { r ->
        GLES30.glFinish()
        val created = (System.nanoTime() - start) / 1e6
        val first = timed { r.draw(mode, 0.1f) }
        repeat(3) { r.draw(other, 0.2f + it / 60f).also { GLES30.glFinish() } }
        val afterSwitch = timed { r.draw(mode, 0.3f) }
        FirstFrames(created, first, afterSwitch)
    }
}

/** GL calls and draw calls of one steady frame of [mode] (a counting GL, in a context of its own). */
private fun callCounts(o: BenchRequest, mode: Mode): Pair<Int, Int> =
    HeadlessRenderer(64, 128, checked = false, counting = true).use { r ->
        repeat(3) { r.draw(mode, 0.5f + it / 60f) }
        r.counter!!.reset()
        r.draw(mode, 0.5f + 3 / 60f)
        r.counter.calls to r.counter.draws
    }

private class Steady(
    val median: Double,
    val min: Double,
    val max: Double,
    val bytesPerFrame: Long,
    val bytesPerProbedFrame: Long,
    val fillBoundRatio: Double,
    val highpRatio: Double
)

/**
 * Steady frames of [mode] interleaved with a full-screen pass of the same shader variant and with an all-highp
 * renderer sharing [r]'s context and target, frame by frame, so drift and noise hit all three alike.
 */
private fun steadyFigures(r: HeadlessRenderer, o: BenchRequest, mode: Mode): Steady {
    val highp = LightingRenderer(LwjglGl(), LightingLab(), highPrecision = true).apply {
        onSurfaceCreated()
        onSurfaceChanged(o.width, o.height)
        lab.select(mode)
    }
    val pass = FullScreenPass(LwjglGl(), r.lab.scenes.getValue(mode).lighting)
    repeat(WARM_UP) {
        r.draw(mode, it / 60f)
        highp.drawFrame(it / 60f)
        pass.draw()
        GLES30.glFinish()
    }
    // glFinish after each frame: without it llvmpipe queues the frames (60 of them took 0.8-1.8 s to drain), and the
    // first timed frame below paid for all of them (the 420-1,070 ms "first frame after clearProbe").
    val bytes = FrameAllocation.bytesPerFrame(o.frames) { r.draw(mode, 1f + it / 60f).also { GLES30.glFinish() } }
    check(FrameAllocation.probeNearCentre(r.lab)) { "bench: nothing to probe in $mode" }
    val probedBytes =
        FrameAllocation.bytesPerFrame(o.frames) { r.draw(mode, 1f + it / 60f).also { GLES30.glFinish() } }
    check(r.renderer.probeShown) { "bench: the probe is not drawn in $mode" }
    r.lab.clearProbe()
    val shipped = DoubleArray(o.frames)
    val high = DoubleArray(o.frames)
    val full = DoubleArray(o.frames)
    for (f in 0 until o.frames) {
        shipped[f] = timed { r.draw(mode, 2f + f / 60f) }
        high[f] = timed { highp.drawFrame(2f + f / 60f) }
        full[f] = timed { pass.draw() }
    }
    pass.close()
    highp.release()
    val median = median(shipped)
    return Steady(
        median,
        shipped.min(),
        shipped.max(),
        bytes,
        probedBytes,
        median / median(full),
        median(high) / median
    )
}

/** The milliseconds [block] takes to draw, glFinish included. */
internal inline fun timed(block: () -> Unit): Double {
    val start = System.nanoTime()
    block()
    GLES30.glFinish()
    return (System.nanoTime() - start) / 1e6
}

internal fun median(values: DoubleArray): Double = values.sorted()[values.size / 2]

private fun printTable(o: BenchRequest, renderer: String, modes: Map<String, Map<String, Any>>) {
    println("# $renderer, ${o.width}x${o.height}, ${o.frames} frames")
    println(
        "%-11s %6s %6s %7s %7s %9s %8s %8s %9s %9s %9s %7s %7s".format(
            Locale.ROOT, "mode", "calls", "draws", "B/frame", "B/probe", "median ms", "min ms", "max ms", "create ms",
            "first ms", "switch ms", "fill x", "highp x"
        )
    )
    for ((name, m) in modes) {
        @Suppress("UNCHECKED_CAST")
        val s = m["steadyMs"] as Map<String, Double>
        println(
            "%-11s %6d %6d %7d %7d %9.2f %8.2f %8.2f %9.2f %9.2f %9.2f %7.2f %7.2f".format(
                Locale.ROOT, name, m["glCallsPerFrame"], m["drawCallsPerFrame"], m["bytesPerFrame"],
                m["bytesPerProbedFrame"], s["median"], s["min"], s["max"], m["surfaceCreatedMs"], m["firstFrameMs"],
                m["firstAfterSwitchMs"], m["fillBoundRatio"], m["highpRatio"]
            )
        )
    }
}

private const val WARM_UP = 10
