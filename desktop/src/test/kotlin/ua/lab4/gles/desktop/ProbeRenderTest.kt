package ua.lab4.gles.desktop

import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.PyramidScene

/**
 * The vector probe on real rendering (highp): at probed pixels spread over every mode's objects, the probe's colour is
 * LightingModel's for its point, and the pixel the GPU drew there (with the arrows on) is that colour clamped, within
 * 2/255; the arrows never cover it. On the turning pyramid the probe follows its point.
 */
class ProbeRenderTest : HeadlessRenderTest(HeadlessRenderer(240, 480, highPrecision = true)) {
    private fun byte(x: Double) = LightingModel.toByte(x)

    /** Pixels showing an object, away from silhouettes and the light point, spread over the picture. */
    private fun surfacePixels(mode: Mode, t: Float): List<Pair<Int, Int>> {
        r.render(mode, t)
        val reference = cpuReference(r.lab, t)
        return (0 until r.height step 23).flatMap { y ->
            (0 until r.width step 31).map { x -> x to y }
        }.filter { (x, y) ->
            reference.itemIds[y * r.width + x] >= 0 && !reference.nearSilhouette(x, y) && !nearLightPoint(r.lab, x, y)
        }
    }

    @Test
    fun `the probe's colour is what the GPU draws at its pixel, in every mode`() {
        for (mode in Mode.entries) {
            r.lab.select(mode)
            r.lab.applyPreset(LightingPreset.ALL_THREE)
            val pixels = surfacePixels(mode, 0.4f)
            assertTrue(pixels.size >= 8, "$mode: ${pixels.size} pixels to probe")
            var worst = 0
            for ((x, y) in pixels) {
                assertTrue(r.lab.probeAt(x + 0.5f, y + 0.5f), "$mode: a surface at $x,$y")
                val image = r.render(mode, 0.4f)
                assertTrue(r.renderer.probeShown)
                val t = r.renderer.probeTerms
                val scene = r.lab.scene
                val model = LightingModel.shade(
                    scene.lighting,
                    Vector3d(t.point),
                    Vector3d(t.normal),
                    Vector3d(scene.light),
                    Vector3d(scene.camera.eye),
                    scene.surfaceColorOf(scene.probe.objectIndex)
                )
                assertEquals(0.0, model.distance(t.color), 1e-9, "$mode $x,$y: LightingModel's colour")
                for (c in 0..2) {
                    val e = kotlin.math.abs(image.channel(x, y, c) - byte(t.color[c]))
                    worst = maxOf(worst, e)
                    assertTrue(e <= 2, "$mode $x,$y channel $c: drew ${image.channel(x, y, c)}, probe ${t.color[c]}")
                }
            }
            println("probe $mode: ${pixels.size} pixels, max |rendered - colour| $worst/255")
            r.lab.clearProbe()
            r.lab.applyPreset(LightingPreset.MODE_DEFAULT)
        }
    }

    @Test
    fun `the probe turns with the pyramid and its pixel stays clear of the arrows`() {
        val lab = r.lab
        lab.select(Mode.PYRAMID)
        r.render(Mode.PYRAMID, 0.3f)
        val xy = FloatArray(2)
        assertTrue(ScreenRay().project(lab.viewProjection, Vector3f(0.1f, 0.55f, 0.45f), lab.width, lab.height, xy))
        assertTrue(lab.probeAt(xy[0], xy[1]))
        val local = Vector3f(lab.scene.probe.worldPoint(lab.scene)).rotateY(-(lab.scene as PyramidScene).angle)
        val image = r.render(Mode.PYRAMID, 1.1f)
        val angle = (lab.scene as PyramidScene).angle
        val moved = Vector3f(local).rotateY(angle)
        assertEquals(0f, moved.distance(lab.scene.probe.worldPoint(lab.scene)), 1e-4f, "turned with the pyramid")
        assertTrue(ScreenRay().project(lab.viewProjection, moved, lab.width, lab.height, xy))
        val x = xy[0].toInt()
        val y = xy[1].toInt()
        val t = r.renderer.probeTerms
        for (c in 0..2) assertTrue(kotlin.math.abs(image.channel(x, y, c) - byte(t.color[c])) <= 2, "pixel $x,$y")
        lab.clearProbe()
        val plain = r.render(Mode.PYRAMID, 1.1f)
        assertEquals(plain[x, y], image[x, y], "the arrows leave the probed pixel as the scene drew it")
        var differs = 0
        for (py in 0 until r.height) for (px in 0 until r.width) if (plain[px, py] != image[px, py]) differs++
        assertTrue(differs > 50, "the arrows are drawn ($differs px differ)")
    }
}
