package ua.lab4.gles.desktop.screens

import java.awt.image.BufferedImage
import java.io.File
import javax.imageio.ImageIO
import ua.lab4.gles.desktop.gl.HeadlessContext
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.desktop.gl.RgbaImage
import ua.lab4.gles.desktop.gl.withGlesDriver
import ua.lab4.gles.engine.render.ScreenComposite

/**
 * `./lab4 screens`, step 2 of 2: for every `<stem>.json` + `<stem>.ui.png` in [uiDir] that the app's Robolectric step wrote
 * (the real framework's layout and drawing, the GL view's rectangle left see-through), renders the engine's frame
 * for the same state headless on Mesa at exactly that rectangle's size and density, and composes: the UI over the
 * frame (alpha blending: the hint's translucent background and the edge strip show the scene through them), black
 * where neither draws. Writes `<stem>.png` and the JSON into [outDir]. The light point is the spec's
 * `lightPointPixels` (the app's [ua.lab4.gles.engine.render.LightPoint] size), the state its `snapshot`; the JSON
 * is read, checked, by [ScreenSpec] (a bad one stops with one line naming the file, before any picture is written).
 */
fun composeScreens(uiDir: File, outDir: File) {
    val out = outDir.apply { mkdirs() }
    val jsons = uiDir.listFiles { f -> f.name.endsWith(".json") }.orEmpty().sortedBy { it.name }
    require(jsons.isNotEmpty()) { "no screens in $uiDir" }
    val specs = jsons.map { ScreenSpec.read(it) }
    withGlesDriver("screens") { HeadlessContext().close() }
    for ((json, spec) in jsons.zip(specs)) {
        val stem = json.name.removeSuffix(".json")
        val ui = ImageIO.read(File(uiDir, "$stem.ui.png")) ?: error("$stem.ui.png missing")
        val frame = renderFrame(spec)
        ImageIO.write(compose(ui, frame, spec.glRect[0], spec.glRect[1]), "png", File(out, "$stem.png"))
        json.copyTo(File(out, json.name), overwrite = true)
        println("wrote ${File(out, "$stem.png")}")
    }
}

/** The engine's frame for [spec]'s mode and scene states at the GL rectangle's size. */
private fun renderFrame(spec: ScreenSpec): RgbaImage =
    HeadlessRenderer(spec.glRect[2], spec.glRect[3], lightPointPixels = spec.lightPointPixels).use { r ->
        r.lab.cover(spec.covered[0], spec.covered[1])
        r.lab.restore(spec.snapshot)
        r.render(spec.mode, spec.time.toFloat())
    }

/** [ui] (ARGB) over [frame] placed at ([x], [y]); black under both: the engine's [ScreenComposite]. */
private fun compose(ui: BufferedImage, frame: RgbaImage, x: Int, y: Int): BufferedImage {
    val argb = ui.getRGB(0, 0, ui.width, ui.height, null, 0, ui.width)
    val screen = ScreenComposite.uiOverFrame(
        ScreenComposite.Pixels(ui.width, ui.height, argb),
        ScreenComposite.Pixels(frame.width, frame.height, frame.pixels),
        x,
        y
    )
    val result = BufferedImage(ui.width, ui.height, BufferedImage.TYPE_INT_RGB)
    result.setRGB(0, 0, ui.width, ui.height, screen.argb, 0, ui.width)
    return result
}
