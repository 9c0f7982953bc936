package ua.lab4.gles.desktop.preview

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertNotEquals
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.lwjgl.glfw.GLFW.GLFW_KEY_B
import org.lwjgl.glfw.GLFW.GLFW_KEY_EQUAL
import org.lwjgl.glfw.GLFW.GLFW_KEY_ESCAPE
import org.lwjgl.glfw.GLFW.GLFW_KEY_KP_ADD
import org.lwjgl.glfw.GLFW.GLFW_KEY_KP_SUBTRACT
import org.lwjgl.glfw.GLFW.GLFW_KEY_L
import org.lwjgl.glfw.GLFW.GLFW_KEY_M
import org.lwjgl.glfw.GLFW.GLFW_KEY_MINUS
import org.lwjgl.glfw.GLFW.GLFW_KEY_N
import org.lwjgl.glfw.GLFW.GLFW_KEY_O
import org.lwjgl.glfw.GLFW.GLFW_KEY_Y
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.ColorSwatch
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/** The preview's key table: every mode has its own key, title and gestures; no key means two things. (No GL.) */
class PreviewKeysTest {
    @Test
    fun `every mode has a key of its own that picks it, and no workbench key or Esc is one of them`() {
        val keys = Mode.entries.map(ModeKeys::key)
        assertEquals(Mode.entries.size, keys.toSet().size, "one key per mode: $keys")
        for (mode in Mode.entries) assertEquals(mode, ModeKeys.mode(ModeKeys.key(mode)))
        val clashes = keys.filter { it in WorkbenchKeys.keys || it == GLFW_KEY_ESCAPE }
        assertTrue(clashes.isEmpty(), "mode keys that are also workbench keys or Esc: $clashes")
        assertTrue(GLFW_KEY_ESCAPE !in WorkbenchKeys.keys)
    }

    @Test
    fun `every mode has its own title and says what a drag does`() {
        val titles = Mode.entries.map(Mode::title)
        assertEquals(Mode.entries.size, titles.toSet().size, "one title per mode: $titles")
        assertEquals(listOf("Diffuse lighting", "Specular lighting", "Pyramid", "Nine Cubes"), titles)
        for (mode in Mode.entries) {
            val lab = LightingLab().apply { select(mode) }
            val title = PreviewTitle.of(lab)
            val adjusts = if (mode == Mode.NINE_CUBES) "wheel): pitch —" else "wheel): height —"
            assertTrue(title.contains(adjusts), title)
            assertTrue(title.startsWith("Lab4_GLES — ${mode.title} — "), title)
            val gestures = if (mode == Mode.NINE_CUBES) "drag ←→ turn, ↑↓ fly" else "drag: move light"
            assertTrue(title.contains(ModeKeys.gestures(lab.scene.traits)) && title.contains(gestures), title)
        }
    }

    @Test
    fun `every workbench key answers in every mode, and another key changes nothing`() {
        for (mode in Mode.entries) {
            for (key in WorkbenchKeys.keys) {
                val lab = LightingLab().apply { select(mode) }
                assertNotNull(WorkbenchKeys.apply(lab, key), "key $key in $mode")
            }
            val lab = LightingLab().apply { select(mode) }
            val before = lab.snapshot()
            assertNull(WorkbenchKeys.apply(lab, GLFW_KEY_M))
            assertEquals(before.controls, lab.snapshot().controls)
        }
    }

    @Test
    fun `O, B and N flip the ambient's place, the reflection and the shading, and a second press undoes it`() {
        val lab = LightingLab().apply { select(Mode.PYRAMID) }
        val own = lab.scene.controls
        WorkbenchKeys.apply(lab, GLFW_KEY_O)
        WorkbenchKeys.apply(lab, GLFW_KEY_B)
        WorkbenchKeys.apply(lab, GLFW_KEY_N)
        val c = lab.scene.controls
        assertEquals(AmbientPlacement.OUTSIDE_F, c.ambientPlacement)
        assertEquals(ReflectionModel.BLINN_PHONG, c.reflection)
        assertEquals(ShadingRate.PER_VERTEX, c.shading)
        assertEquals(own.with(c.ambientPlacement).with(c.reflection).with(c.shading), c)
        for (key in listOf(GLFW_KEY_O, GLFW_KEY_B, GLFW_KEY_N)) WorkbenchKeys.apply(lab, key)
        assertEquals(own, lab.scene.controls)
    }

    @Test
    fun `+ adds a light and selects it, − removes the last one, light 1 stays, and the title says how many`() {
        val lab = LightingLab().apply { select(Mode.PYRAMID) }
        assertFalse(PreviewTitle.of(lab).contains("lights,"), "one light: no count in the title")
        assertEquals(
            "light 2 added and selected: drag it, the height drag raises it",
            WorkbenchKeys.apply(lab, GLFW_KEY_EQUAL)
        )
        assertEquals(2 to 1, lab.scene.lightCount to lab.scene.selectedLight)
        assertTrue(PreviewTitle.of(lab).contains("2 lights, light 2 selected"), PreviewTitle.of(lab))
        WorkbenchKeys.apply(lab, GLFW_KEY_KP_ADD)
        WorkbenchKeys.apply(lab, GLFW_KEY_EQUAL)
        assertEquals("4 lights is the most", WorkbenchKeys.apply(lab, GLFW_KEY_EQUAL))
        assertEquals(4, lab.scene.lightCount)
        assertEquals("light 4 removed", WorkbenchKeys.apply(lab, GLFW_KEY_MINUS))
        WorkbenchKeys.apply(lab, GLFW_KEY_KP_SUBTRACT)
        WorkbenchKeys.apply(lab, GLFW_KEY_MINUS)
        assertEquals(1, lab.scene.lightCount)
        assertEquals("light 1 stays", WorkbenchKeys.apply(lab, GLFW_KEY_MINUS))
        val cubes = LightingLab().apply { select(Mode.NINE_CUBES) }
        assertEquals("one light here, the camera's", WorkbenchKeys.apply(cubes, GLFW_KEY_EQUAL))
        assertEquals(1, cubes.scene.lightCount)
    }

    @Test
    fun `with an added light selected L and Y - H change its colour and intensity, not light 1's`() {
        val lab = LightingLab().apply { select(Mode.DIFFUSE) }
        val own = lab.scene.controls
        WorkbenchKeys.apply(lab, GLFW_KEY_EQUAL)
        val hue = Vector3f(lab.scene.lightHue(1))
        WorkbenchKeys.apply(lab, GLFW_KEY_L)
        WorkbenchKeys.apply(lab, GLFW_KEY_Y)
        WorkbenchKeys.apply(lab, GLFW_KEY_Y)
        assertEquals(own, lab.scene.controls, "light 1's colour and I are the controls: unchanged")
        assertNotEquals(hue, lab.scene.lightHue(1))
        assertEquals(ColorSwatch.entries.first().rgb, lab.scene.lightHue(1), "its hue was no swatch: the first")
        assertEquals(own.intensity + 0.2f, lab.scene.lightIntensity(1), 1e-6f)
        WorkbenchKeys.apply(lab, GLFW_KEY_MINUS)
        WorkbenchKeys.apply(lab, GLFW_KEY_Y)
        assertEquals(own.intensity + 0.1f, lab.scene.controls.intensity, 1e-6f, "light 1 selected again: its I")
    }

    @Test
    fun `the title names the mode and the probe switch`() {
        val lab = LightingLab().apply { select(Mode.PYRAMID) }
        assertTrue(PreviewTitle.of(lab).contains("— Pyramid —"), PreviewTitle.of(lab))
        lab.probing = true
        assertTrue(PreviewTitle.of(lab).contains("PROBE ON"), PreviewTitle.of(lab))
    }
}
