package ua.lab4.gles.engine.input

import net.jqwik.api.Arbitraries
import net.jqwik.api.Arbitrary
import net.jqwik.api.ForAll
import net.jqwik.api.Property
import net.jqwik.api.Provide
import net.jqwik.api.Tuple
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.LitByDraggedLight
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.QuadScene

class LightDragControllerTest {
    private val screenW = 1080
    private val screenH = 2400

    private fun lab(mode: Mode = Mode.DIFFUSE) = LightingLab().apply {
        resize(screenW, screenH)
        select(mode)
    }

    private fun LightingLab.light() = Vector3f((scene as LitByDraggedLight).light)

    private fun LightingLab.screenOfLight(): FloatArray {
        val out = FloatArray(2)
        assertTrue(ScreenRay().project(viewProjection, light(), screenW, screenH, out))
        return out
    }

    @Test
    fun `after a drag the light projects back under the finger`() {
        for (mode in listOf(Mode.DIFFUSE, Mode.SPECULAR, Mode.PYRAMID)) {
            val lab = lab(mode)
            lab.touch(540f, 1200f, 1)
            for ((x, y) in listOf(480f to 1150f, 600f to 1230f, 560f to 1111f)) {
                assertTrue(lab.touch(x, y, 1), "light moved in $mode")
                val back = lab.screenOfLight()
                assertEquals(x, back[0], 0.5f, "$mode x")
                assertEquals(y, back[1], 0.5f, "$mode y")
            }
        }
    }

    @Test
    fun `the light stays inside the box when dragged off the scene`() {
        val lab = lab()
        lab.touch(540f, 1200f, 1)
        lab.touch(0f, 0f, 1) // towards the horizon: far away
        lab.touch(-5000f, 99999f, 1)
        assertTrue(QuadScene.BOX.contains(lab.light()), "light ${lab.light()}")
    }

    @Test
    fun `two fingers up raise the light by the screen fraction, within bounds`() {
        val lab = lab()
        val before = lab.light().y
        lab.touch(500f, 1500f, 2)
        lab.touch(500f, 1500f - screenH / 6f, 2) // a sixth of the screen up
        assertEquals(before + LightDragController.DEFAULT_HEIGHT_PER_SCREEN / 6f, lab.light().y, 1e-4f)
        lab.touch(500f, -50_000f, 2)
        assertEquals(QuadScene.BOX.maxY, lab.light().y)
        lab.touch(500f, 90_000f, 2)
        assertEquals(QuadScene.BOX.minY, lab.light().y)
    }

    @Test
    fun `adding and lifting fingers never makes the light jump`() {
        val lab = lab()
        lab.touch(500f, 1200f, 1)
        val start = lab.light()
        assertFalse(lab.touch(800f, 1400f, 2), "second finger down: centroid jumps, light must not")
        assertEquals(start, lab.light())
        assertFalse(lab.touch(900f, 1000f, 1), "a finger lifted: the remaining one is elsewhere")
        assertEquals(start, lab.light())
        // The remaining finger now drags relatively: moving it by the same amount moves the light like a drag.
        lab.touch(950f, 1000f, 1)
        assertTrue(lab.light().x > start.x, "dragging right moves the light right")
        assertFalse(lab.touch(0f, 0f, 0))
    }

    @Test
    fun `NaN and infinite touches change nothing`() {
        val lab = lab()
        lab.touch(500f, 1200f, 1)
        val before = lab.light()
        assertFalse(lab.touch(Float.NaN, 100f, 1))
        assertFalse(lab.touch(100f, Float.POSITIVE_INFINITY, 1))
        assertEquals(before, lab.light())
    }

    @Property(tries = 200)
    fun `any touch sequence keeps the light finite and inside the box`(
        @ForAll("touches") samples: List<Tuple.Tuple3<Float, Float, Int>>
    ) {
        val lab = lab(Mode.PYRAMID)
        for (s in samples) lab.touch(s.get1(), s.get2(), s.get3())
        val light = lab.light()
        assertTrue(light.isFinite && (lab.scene as LitByDraggedLight).let { true })
        assertTrue(ua.lab4.gles.engine.scene.PyramidScene.BOX.contains(light), "light $light")
    }

    @Provide
    fun touches(): Arbitrary<List<Tuple.Tuple3<Float, Float, Int>>> {
        val coordinate = Arbitraries.oneOf(
            Arbitraries.floats().between(-3000f, 5000f),
            Arbitraries.of(Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY, 0f)
        )
        val count = Arbitraries.integers().between(-1, 4)
        return net.jqwik.api.Combinators.combine(coordinate, coordinate, count).`as` { x, y, c -> Tuple.of(x, y, c) }
            .list().ofMaxSize(40)
    }
}
