package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertNotEquals
import org.junit.jupiter.api.Assertions.assertThrows
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.LightingVariant

/**
 * Adding, removing, picking and saving lights through [LightingLab], as the workbench and the tools do: a 1080 × 2400
 * phone in portrait.
 */
class SeveralLightsTest {
    private val lab = LightingLab().apply { resize(W, H) }
    private val scene get() = lab.scene as LitByDraggedLight

    private fun position(j: Int) = Vector3f(lab.scene.lights.position(j))

    /** Where light [j] is drawn, pixels from the top-left. */
    private fun onScreen(j: Int): FloatArray =
        FloatArray(2).also { check(ScreenRay().project(lab.viewProjection, position(j), W, H, it)) }

    @Test
    fun `a light is added where none is, selected, with its own hue, and the formula sums with ambient outside F(D)`() {
        val first = position(0)
        assertTrue(lab.addLight())
        assertEquals(2, lab.scene.lightCount)
        assertEquals(1, lab.scene.selectedLight)
        assertEquals(first, position(0), "light 1 stays where it was")
        assertTrue(position(1).distance(first) > 0.5f, "light 2 does not cover light 1: ${position(1)}")
        assertEquals(first.y, position(1).y, 1e-6f, "at light 1's height")
        val margin = ua.lab4.gles.engine.input.EdgeStrip.width(W, H)
        val drawn = onScreen(1)
        assertTrue(drawn[0] in margin..W - margin && drawn[1] in margin..H - margin, "where a finger can take it")
        assertNotEquals(scene.lightHue(0), scene.lightHue(1))
        assertEquals(scene.lightIntensity(0), scene.lightIntensity(1))
        val variant = lab.scene.lighting.variant
        assertEquals(2, variant.lights)
        assertEquals(AmbientPlacement.OUTSIDE_F, variant.ambient)
    }

    @Test
    fun `four is the cap, light 1 stays, and Nine Cubes keeps its one light`() {
        repeat(LightingVariant.MAX_LIGHTS - 1) { assertTrue(lab.addLight()) }
        assertFalse(lab.addLight())
        val spots = (0 until 4).map { position(it) }
        assertEquals(4, spots.distinct().size, "four lights at four places: $spots")
        repeat(3) { assertTrue(lab.removeLight()) }
        assertFalse(lab.removeLight())
        assertEquals(1, lab.scene.lightCount)
        assertEquals(0, lab.scene.selectedLight)
        assertEquals(LightingVariant.AMBIENT_DIFFUSE_ATTENUATED, lab.scene.lighting.variant, "back to the mode's own")
        lab.select(Mode.NINE_CUBES)
        assertFalse(lab.addLight())
        assertFalse(lab.removeLight())
        assertFalse(lab.placeLight(Mode.NINE_CUBES, 0f, 1f, 0f, 1))
    }

    @Test
    fun `a press drags the light nearest the pointer, and the height control moves the one touched last`() {
        lab.addLight()
        val one = position(0)
        val press = onScreen(0)
        val away = if (onScreen(1)[0] > press[0]) -120f else 120f // drag light 1 away from light 2
        lab.touch(press[0] + 5f, press[1] + 5f, 1, newGesture = true)
        lab.touch(press[0] + away, press[1] + 60f, 1)
        lab.touch(0f, 0f, 0)
        assertEquals(0, lab.scene.selectedLight, "the press was next to light 1")
        assertNotEquals(one, position(0))
        val two = position(1)
        val at2 = onScreen(1)
        lab.touch(at2[0] - 4f, at2[1], 1, newGesture = true)
        lab.touch(at2[0] - 4f, at2[1], 0)
        assertEquals(1, lab.scene.selectedLight)
        val heightBefore = lab.scene.adjustedValue
        val moved0 = position(0)
        lab.touch(500f, 1400f, 2, newGesture = true)
        lab.touch(500f, 1000f, 2)
        lab.touch(0f, 0f, 0)
        assertTrue(position(1).y > two.y, "two fingers up raise light 2")
        assertEquals(position(1).y, lab.scene.adjustedValue)
        assertTrue(lab.scene.adjustedValue > heightBefore)
        assertEquals(moved0, position(0), "light 1 did not move")
    }

    @Test
    fun `selectLight picks a light without moving any, and no such light changes nothing`() {
        lab.addLight()
        val before = (0..1).map { position(it) }
        assertTrue(lab.selectLight(0))
        assertEquals(0, lab.scene.selectedLight)
        assertFalse(lab.selectLight(0), "already selected")
        assertFalse(lab.selectLight(2))
        assertFalse(lab.selectLight(-1))
        assertEquals(0, lab.scene.selectedLight)
        assertEquals(before, (0..1).map { position(it) })
        lab.select(Mode.NINE_CUBES)
        assertFalse(lab.selectLight(0))
    }

    @Test
    fun `a cancelled press puts every light and the selection back`() {
        lab.addLight()
        val before = (0..1).map { position(it) }
        val at1 = onScreen(0)
        lab.touch(at1[0], at1[1], 1, newGesture = true)
        lab.touch(at1[0] + 200f, at1[1] + 100f, 1)
        assertEquals(0, lab.scene.selectedLight)
        assertTrue(lab.cancelGesture())
        assertEquals(before, (0..1).map { position(it) })
        assertEquals(1, lab.scene.selectedLight, "the light selected before the press")
    }

    @Test
    fun `lights, hues, intensities and the selection survive a snapshot, and garbage is ignored`() {
        lab.addLight()
        lab.addLight()
        lab.setLightColor(2, Vector3f(0.2f, 0.4f, 1f), 3.5f)
        lab.placeLight(Mode.DIFFUSE, 1f, 2f, -1f, 1)
        val snapshot = lab.snapshot()
        val restored = LightingLab().apply { resize(W, H) }
        restored.restore(snapshot)
        val s = restored.scene as LitByDraggedLight
        assertEquals(3, s.lightCount)
        assertEquals(2, s.selectedLight)
        assertEquals(Vector3f(1f, 2f, -1f), Vector3f(s.lights.position(1)))
        assertEquals(Vector3f(0.2f, 0.4f, 1f), Vector3f(s.lightHue(2)))
        assertEquals(3.5f, s.lightIntensity(2))
        assertEquals(Vector3f(0.7f, 1.4f, 3.5f), Vector3f(s.lights.color(2)))
        assertEquals(3, s.lighting.variant.lights)

        val good = snapshot.sceneStates.getValue(Mode.DIFFUSE)
        for (bad in garbage(good)) {
            val fresh = LightingLab()
            fresh.restore(snapshot.copy(sceneStates = mapOf(Mode.DIFFUSE to bad)))
            assertEquals(1, fresh.scene.lightCount, "ignored: ${bad.toList()}")
        }
    }

    @Test
    fun `a colour out of range is refused with its reason and nothing changes`() {
        lab.addLight()
        val hue = Vector3f(scene.lightHue(1))
        val e = assertThrows(IllegalArgumentException::class.java) { lab.setLightColor(1, Vector3f(2f, 0f, 0f), 1f) }
        assertTrue(e.message!!.contains("light 2"), e.message)
        assertThrows(IllegalArgumentException::class.java) { lab.setLightColor(1, hue, Float.NaN) }
        assertThrows(IllegalArgumentException::class.java) { lab.setLightColor(3, hue, 1f) }
        assertEquals(hue, Vector3f(scene.lightHue(1)))
        assertTrue(lab.setLightColor(0, Vector3f(1f, 0f, 0f), 2f), "light 1's colour goes into the controls")
        assertEquals(Vector3f(1f, 0f, 0f), Vector3f(lab.scene.controls.lightColor))
        assertEquals(2f, lab.scene.controls.intensity)
    }

    /** [good] broken in every way a saved state can be: sizes, counts, indexes, NaN, colours out of range. */
    private fun garbage(good: FloatArray): List<FloatArray> = listOf(
        good.copyOf(good.size - 1),
        good.copyOf().also { it[3] = 5f },
        good.copyOf().also { it[3] = 2.5f },
        good.copyOf().also { it[4] = 3f },
        good.copyOf().also { it[4] = -1f },
        good.copyOf().also { it[6] = Float.NaN },
        good.copyOf().also { it[8] = 1.5f },
        good.copyOf().also { it[11] = 9f },
        FloatArray(5)
    )

    private companion object {
        const val W = 1080
        const val H = 2400
    }
}
