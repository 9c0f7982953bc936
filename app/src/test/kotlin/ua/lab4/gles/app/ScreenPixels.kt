package ua.lab4.gles.app

import org.joml.Vector3f
import org.junit.Assert.assertTrue
import ua.lab4.gles.app.screens.PhoneScreen
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.scene.LightingLab

/** Where things of a [PhoneScreen] are on its screen, found with the engine as the screen shows it. */
internal object ScreenPixels {
    /**
     * The engine as [s] shows it: framed at the GL view's size and covered edges, in its mode, at the Pyramid's time.
     */
    fun labOf(s: PhoneScreen) = LightingLab().apply {
        resize(s.glRect.width(), s.glRect.height())
        cover(s.covered.right, s.covered.bottom)
        restore(s.snapshot!!.copy(mode = s.mode))
        update(PhoneScreen.PYRAMID_TIME)
    }

    /** The screen pixel of [world], a point of [lab] (the engine as [s] shows it, [labOf]). */
    fun pixelOf(s: PhoneScreen, lab: LightingLab, world: Vector3f): Pair<Int, Int> {
        val p = FloatArray(2)
        assertTrue(ScreenRay().project(lab.viewProjection, world, lab.width, lab.height, p))
        return Pair(s.glRect.left + p[0].toInt(), s.glRect.top + p[1].toInt())
    }

    /** The screen pixel of [s]'s light point. */
    fun lightPixel(s: PhoneScreen): Pair<Int, Int> = labOf(s).let { pixelOf(s, it, Vector3f(it.scene.light)) }
}
