@file:JvmName("ShotsMain")

package ua.lab4.gles.desktop

import java.io.File
import java.util.Locale
import kotlin.system.exitProcess
import ua.lab4.gles.engine.scene.LitByDraggedLight
import ua.lab4.gles.engine.scene.Mode

/** Times (seconds) of the extra Pyramid frames. */
val PYRAMID_FRAME_TIMES = listOf(0f, 0.2f, 0.6f, 1f, 2f)

/** File name stem of each mode's screenshot. */
fun Mode.shotName(): String = when (this) {
    Mode.DIFFUSE -> "diffuse"
    Mode.SPECULAR -> "specular"
    Mode.PYRAMID -> "pyramid"
    Mode.NINE_CUBES -> "cubes"
}

/** `./lab4 shots`: see [SHOTS_USAGE]. */
fun main(args: Array<String>) {
    if (args.any { it == "-h" || it == "--help" }) {
        println(SHOTS_USAGE)
        return
    }
    val options = try {
        ShotsOptions.parse(args)
    } catch (e: IllegalArgumentException) {
        System.err.println(e.message)
        exitProcess(2)
    }
    renderShots(options)
}

/** Renders what [options] ask for (see [SHOTS_USAGE]); the report uses it too. */
fun renderShots(options: ShotsOptions) {
    withGlesDriver("shots") { HeadlessRenderer(options.width, options.height) }.use { r ->
        println("rendering on ${r.context.renderer}, ${r.context.version}")
        options.light?.let { (x, y, z) ->
            r.lab.scenes.values.filterIsInstance<LitByDraggedLight>().forEach { it.lightDrag.set(x, y, z) }
        }
        if (options.changesLighting) {
            for (scene in r.lab.scenes.values) scene.controls = options.controls(scene.defaultControls)
        }
        val frames = options.modes.map { Triple(it.shotName(), it, options.time) } +
            if (options.mode != null) {
                emptyList()
            } else {
                PYRAMID_FRAME_TIMES.map { t -> Triple("pyramid-t${"%.1f".format(Locale.ROOT, t)}", Mode.PYRAMID, t) }
            }
        for ((stem, mode, t) in frames) {
            val png = File(options.out, "$stem.png")
            val probe = options.probe?.let { (x, y) -> probeShot(r, mode, t, x, y) }
            val image = r.render(mode, t)
            probe?.read(r.renderer, image)
            image.savePng(png)
            ShotReport.write(File(options.out, "$stem.json"), r.lab, t, probe)
            println(
                "wrote $png" + (
                    probe?.let { p ->
                        " (probe at ${p.pixel.joinToString(",")}: ${p.summary()})"
                    } ?: ""
                    )
            )
            r.lab.clearProbe()
        }
        if (options.components) writeComponents(r, options)
        if (options.gif) writePyramidTurn(r, options)
    }
}

/**
 * Places the probe at pixel ([x], [y]) of [mode] at [t] (one frame first, so the matrices and the pyramid's turn are
 * those of the picture); the numbers are read from the next frame, the one saved, by the caller.
 */
private fun probeShot(r: HeadlessRenderer, mode: Mode, t: Float, x: Int, y: Int): ProbeReport {
    r.draw(mode, t)
    val hit = r.lab.probeAt(x + 0.5f, y + 0.5f)
    if (!hit) println("probe: no surface at pixel $x,$y in ${mode.shotName()} (background)")
    return ProbeReport(x, y, hit)
}

/** Every mode's term figures ([termFigures]): same view and light, PNG + JSON each. */
private fun writeComponents(r: HeadlessRenderer, options: ShotsOptions) {
    for (mode in options.modes) {
        val scene = r.lab.scenes.getValue(mode)
        val own = scene.controls
        for ((name, controls) in termFigures(own)) {
            scene.controls = controls
            val stem = "${mode.shotName()}-$name"
            r.render(mode, options.time).savePng(File(options.out, "$stem.png"))
            ShotReport.write(File(options.out, "$stem.json"), r.lab, options.time)
            println("wrote ${File(options.out, "$stem.png")}")
        }
        scene.controls = own
    }
}

/** pyramid-turn.gif: one full turn of the Pyramid, 20 frames a second. */
private fun writePyramidTurn(r: HeadlessRenderer, options: ShotsOptions) {
    val frames = (0 until GIF_FRAMES).map { r.render(Mode.PYRAMID, it / GIF_FPS) }
    val gif = File(options.out, "pyramid-turn.gif")
    TurnGif.write(gif, frames, delayCentiseconds = 100 / GIF_FPS.toInt())
    println("wrote $gif (${gif.length() / 1024} KB, $GIF_FRAMES frames at ${GIF_FPS.toInt()} fps)")
}

private const val GIF_FPS = 20f

/** One full turn: 8 s at 45°/s. */
private val GIF_FRAMES = (ua.lab4.gles.engine.scene.PyramidScene.PERIOD_SECONDS * GIF_FPS).toInt()
