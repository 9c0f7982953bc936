package ua.lab4.gles.engine.scene

import org.joml.Matrix4f
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertArrayEquals
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.input.EdgeStrip
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.lighting.PhongTerms

/** The vector probe without GL: picking, sticking to its point, routing, saving. */
class VectorProbeTest {
    private fun lab(mode: Mode) = LightingLab().apply {
        resize(1080, 2400)
        select(mode)
        update(0.0)
    }

    private fun pixelOf(lab: LightingLab, p: Vector3f): FloatArray =
        FloatArray(2).also { assertTrue(ScreenRay().project(lab.viewProjection, p, lab.width, lab.height, it)) }

    @Test
    fun `a pick lands on the surface point under the pixel, with its face normal`() {
        val lab = lab(Mode.DIFFUSE)
        val target = Vector3f(0.4f, 0f, -0.3f)
        val (x, y) = pixelOf(lab, target).let { it[0] to it[1] }
        assertTrue(lab.probeAt(x, y))
        val probe = lab.scene.probe
        assertEquals(0, probe.objectIndex)
        val p = probe.worldPoint(lab.scene)
        assertEquals(0f, target.distance(p), 1e-3f)
        assertEquals(0f, Vector3f(0f, 1f, 0f).distance(probe.worldNormal(lab.scene)), 1e-6f)
    }

    @Test
    fun `the background is no hit and leaves the probe as it was`() {
        val lab = lab(Mode.DIFFUSE)
        assertFalse(lab.probeAt(5f, 5f), "the top-left corner shows no quad")
        assertFalse(lab.scene.probe.active)
        assertFalse(lab.probeAt(Float.NaN, 3f))
        val centre = pixelOf(lab, Vector3f(0f))
        assertTrue(lab.probeAt(centre[0], centre[1]))
        val before = lab.scene.probe.saveState()
        assertFalse(lab.probeAt(5f, 5f))
        assertArrayEquals(before, lab.scene.probe.saveState())
    }

    @Test
    fun `the nearest front face wins - the pyramid in front of the board`() {
        val lab = lab(Mode.PYRAMID)
        val apexSide = pixelOf(lab, Vector3f(0f, PyramidScene.BASE_Y + 0.5f, 0.3f))
        assertTrue(lab.probeAt(apexSide[0], apexSide[1]))
        assertEquals(0, lab.scene.probe.objectIndex, "the pyramid, not the board behind it")
    }

    @Test
    fun `the probe turns with the pyramid and stays put when the light moves`() {
        val lab = lab(Mode.PYRAMID)
        val scene = lab.scene as PyramidScene
        val px = pixelOf(lab, Vector3f(0.1f, 0.55f, 0.45f))
        assertTrue(lab.probeAt(px[0], px[1]))
        val start = Vector3f(scene.probe.worldPoint(scene))
        lab.update(1.0)
        val turned = Vector3f(scene.probe.worldPoint(scene))
        val expected = Matrix4f().rotationY(scene.angle).transformPosition(Vector3f(start))
        assertEquals(0f, expected.distance(turned), 1e-5f, "rotated by the pyramid's angle")
        assertTrue(start.distance(turned) > 0.1f)
        scene.lightDrag.set(-1f, 2f, 1f)
        assertEquals(0f, turned.distance(scene.probe.worldPoint(scene)), 0f)
    }

    @Test
    fun `the numbers are LightingModel's for the scene's state`() {
        val lab = lab(Mode.PYRAMID)
        lab.applyPreset(LightingPreset.ALL_THREE)
        val px = pixelOf(lab, Vector3f(0.1f, 0.55f, 0.45f))
        assertTrue(lab.probeAt(px[0], px[1]))
        val scene = lab.scene
        val t = PhongTerms()
        assertTrue(scene.probe.read(scene, t))
        val expected = LightingModel.shade(
            scene.lighting,
            Vector3d(scene.probe.worldPoint(scene)),
            Vector3d(scene.probe.worldNormal(scene)),
            Vector3d(scene.light),
            Vector3d(scene.camera.eye),
            scene.objects[0].color
        )
        assertEquals(0.0, expected.distance(t.color), 1e-12)
        assertEquals(scene.probe.worldPoint(scene).distance(scene.light).toDouble(), t.distance, 1e-5)
    }

    @Test
    fun `while probing a one-pointer drag probes, the light stays, the strip still adjusts`() {
        val lab = lab(Mode.SPECULAR)
        val light = Vector3f(lab.scene.light)
        lab.probing = true
        val a = pixelOf(lab, Vector3f(-0.5f, 0f, 0.2f))
        val b = pixelOf(lab, Vector3f(0.6f, 0f, -0.4f))
        assertTrue(lab.touch(a[0], a[1], 1, newGesture = true))
        assertTrue(lab.touch(b[0], b[1], 1))
        lab.touch(b[0], b[1], 0)
        assertEquals(light, Vector3f(lab.scene.light), "probing never moves the light")
        assertEquals(0f, Vector3f(0.6f, 0f, -0.4f).distance(lab.scene.probe.worldPoint(lab.scene)), 1e-3f)
        val stripX = lab.width - EdgeStrip.width(lab.width, lab.height) / 2f
        lab.touch(stripX, 1200f, 1, newGesture = true)
        lab.touch(stripX, 900f, 1)
        lab.touch(stripX, 900f, 0)
        assertTrue(lab.scene.light.y() > light.y(), "the edge strip raised the light")
        lab.probing = false
        lab.touch(500f, 1500f, 1, newGesture = true)
        lab.touch(650f, 1300f, 1)
        assertFalse(Vector3f(lab.scene.light).equals(light), "probe off: drags move the light again")
        assertTrue(lab.scene.probe.active, "the probe stays where it was")
    }

    @Test
    fun `controls, probes and the switch survive a snapshot, garbage does not break a restore`() {
        val lab = lab(Mode.PYRAMID)
        lab.applyPreset(LightingPreset.CYAN_ON_YELLOW)
        val px = pixelOf(lab, Vector3f(0.1f, 0.55f, 0.45f))
        lab.probeAt(px[0], px[1])
        lab.probing = true
        val snapshot = lab.snapshot()
        val restored = LightingLab().apply { restore(snapshot) }
        assertEquals(Mode.PYRAMID, restored.mode)
        assertTrue(restored.probing)
        assertEquals(lab.scene.controls, restored.scene.controls)
        assertEquals(lab.scene.lighting, restored.scene.lighting)
        assertArrayEquals(lab.scene.probe.saveState(), restored.scene.probe.saveState(), 1e-6f)
        assertEquals(
            restored.scenes.getValue(Mode.DIFFUSE).defaultControls,
            restored.scenes.getValue(Mode.DIFFUSE).controls
        )

        val garbage = snapshot.copy(
            controls = mapOf(Mode.PYRAMID to null),
            probes = mapOf(Mode.PYRAMID to floatArrayOf(99f, 0f, 0f, 0f, 0f, 1f, 0f))
        )
        val safe = LightingLab().apply { restore(garbage) }
        assertEquals(safe.scene.defaultControls, safe.scene.controls)
        assertFalse(safe.scene.probe.active, "object 99 does not exist")
    }

    @Test
    fun `surface colour replaces every object's own, and reset brings the defaults back`() {
        val lab = lab(Mode.PYRAMID)
        val yellow = Vector3f(1f, 1f, 0f)
        assertTrue(lab.setControls(lab.scene.controls.copy(surfaceColor = yellow)))
        for (i in lab.scene.objects.indices) assertEquals(yellow, lab.scene.surfaceColorOf(i))
        assertFalse(lab.setControls(lab.scene.controls), "the same controls change nothing")
        lab.applyPreset(LightingPreset.MODE_DEFAULT)
        assertEquals(lab.scene.defaultLighting, lab.scene.lighting)
        assertEquals(lab.scene.objects[1].color, lab.scene.surfaceColorOf(1))
        assertEquals(LightingControls.of(lab.scene.defaultLighting), lab.scene.controls)
    }
}
