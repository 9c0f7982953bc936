package ua.lab4.gles.desktop.shots

import java.io.File
import java.util.Locale
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.desktop.gl.withGlesDriver
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.PyramidScene

/** Times (seconds) of the extra Pyramid frames. */
val PYRAMID_FRAME_TIMES: List<Float> = listOf(0f, 0.2f, 0.6f, 1f, 2f)

/**
 * Renders what [request] asks for, headless on Mesa: `<mode>.png` + `.json` per mode (and the pyramid-t frames when
 * every mode is asked for), the term figures, the turn GIF and the probe as asked. `./lab4 shots` and the report call it.
 */
fun renderShots(request: ShotRequest) {
    withGlesDriver("shots") { HeadlessRenderer(request.width, request.height) }.use { r ->
        println("rendering on ${r.context.renderer}, ${r.context.version}")
        request.light?.let { p -> for (mode in Mode.entries) r.lab.placeLight(mode, p.x(), p.y(), p.z()) }
        if (request.changesLighting) {
            for (scene in r.lab.scenes.values) scene.controls = request.controls(scene.defaultControls)
        }
        addLights(r.lab, request.modes, request.lights)
        val frames = request.modes.map { Triple(it.fileStem, it, request.time) } +
            if (request.mode != null) {
                emptyList()
            } else {
                PYRAMID_FRAME_TIMES.map { t -> Triple("pyramid-t${"%.1f".format(Locale.ROOT, t)}", Mode.PYRAMID, t) }
            }
        for ((stem, mode, t) in frames) {
            val png = File(request.out, "$stem.png")
            val probe = request.probe?.let { (x, y) -> probeShot(r, mode, t, x, y) }
            val image = r.render(mode, t)
            probe?.read(r.renderer, image)
            image.savePng(png)
            ShotReport.write(File(request.out, "$stem.json"), r.lab, t, probe)
            println(
                "wrote $png" + (
                    probe?.let { p ->
                        " (probe at ${p.pixel.joinToString(",")}: ${p.summary()})"
                    } ?: ""
                    )
            )
            r.lab.clearProbe()
        }
        if (request.components) writeComponents(r, request)
        if (request.gif) writePyramidTurn(r, request)
    }
}

/**
 * Adds [lights] (2, 3, 4 in order) to each of [modes] that takes them ([LightOptions.addsLights]; Nine Cubes keeps
 * its camera light, said in one line), each placed and coloured through [LightingLab]'s operations; a value the
 * engine rejects throws.
 */
private fun addLights(lab: LightingLab, modes: List<Mode>, lights: List<ExtraLight>) {
    if (lights.isEmpty()) return
    val shown = lab.mode
    for (mode in modes) {
        lab.select(mode)
        for ((k, light) in lights.withIndex()) {
            val j = k + 1
            if (!lab.addLight()) {
                if (j == 1) println("${mode.fileStem}: its one light is the camera's (--light2 and on: modes 1-3)")
                break
            }
            val p = light.position
            lab.placeLight(mode, p.x(), p.y(), p.z(), j)
            if (light.hue != null || light.intensity != null) {
                lab.setLightColor(j, light.hue ?: lab.scene.lightHue(j), light.intensity ?: lab.scene.lightIntensity(j))
            }
        }
    }
    lab.select(shown)
}

/**
 * Places the probe at pixel ([x], [y]) of [mode] at [t] (one frame first, so the matrices and the pyramid's turn are
 * those of the picture); the numbers are read from the next frame, the one saved, by the caller.
 */
private fun probeShot(r: HeadlessRenderer, mode: Mode, t: Float, x: Int, y: Int): ProbeReport {
    r.draw(mode, t)
    val hit = r.lab.probeAt(x + 0.5f, y + 0.5f)
    if (!hit) println("probe: no surface at pixel $x,$y in ${mode.fileStem} (background)")
    return ProbeReport(x, y, hit)
}

/** Every mode's term figures ([termFigures]): same view and light, PNG + JSON each. */
private fun writeComponents(r: HeadlessRenderer, request: ShotRequest) {
    for (mode in request.modes) {
        val scene = r.lab.scenes.getValue(mode)
        val own = scene.controls
        for ((name, controls) in termFigures(own)) {
            scene.controls = controls
            val stem = "${mode.fileStem}-$name"
            r.render(mode, request.time).savePng(File(request.out, "$stem.png"))
            ShotReport.write(File(request.out, "$stem.json"), r.lab, request.time)
            println("wrote ${File(request.out, "$stem.png")}")
        }
        scene.controls = own
    }
}

/** pyramid-turn.gif: one full turn of the Pyramid, 20 frames a second. */
private fun writePyramidTurn(r: HeadlessRenderer, request: ShotRequest) {
    val frames = (0 until GIF_FRAMES).map { r.render(Mode.PYRAMID, it / GIF_FPS) }
    val gif = File(request.out, "pyramid-turn.gif")
    TurnGif.write(gif, frames, delayCentiseconds = 100 / GIF_FPS.toInt())
    println("wrote $gif (${gif.length() / 1024} KB, $GIF_FRAMES frames at ${GIF_FPS.toInt()} fps)")
}

private const val GIF_FPS = 20f

/** One full turn: 8 s at 45°/s. */
private val GIF_FRAMES = (PyramidScene.PERIOD_SECONDS * GIF_FPS).toInt()
