package ua.lab4.gles.app

import android.os.Bundle
import org.joml.Vector3f
import org.junit.Assert.assertArrayEquals
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import ua.lab4.gles.R
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelChoices
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/** Rotation and process death (recreate) keep the mode, the lights, the camera and the controls, old Bundles too. */
@RunWith(RobolectricTestRunner::class)
class SavedStateTest {
    @Test
    fun `recreate keeps mode, light and camera`() {
        val controller = Robolectric.buildActivity(MainActivity::class.java).setup()
        val first = controller.get()
        val view = first.glView!!
        val lab = view.engine.lab
        view.onGlThread { lab.resize(1080, 2400) } // what onSurfaceChanged does on a device
        val touches = Touches()
        touches.drag(view, 500f to 1150f, 650f to 1300f) // moves the Diffuse light
        shadowOf(first).clickMenuItem(R.id.mode_nine_cubes)
        touches.drag(view, 500f to 1000f, 700f to 700f) // turns and flies the camera
        val expected = view.onGlThread { lab.snapshot() }

        controller.recreate()
        val second = controller.get()
        val restored = second.glView!!.onGlThread { second.glView!!.engine.lab.snapshot() }
        assertEquals(Mode.NINE_CUBES, second.workbench!!.mode)
        assertEquals(Mode.NINE_CUBES, restored.mode)
        for (mode in Mode.entries) {
            assertArrayEquals(
                "$mode state",
                expected.sceneStates.getValue(mode),
                restored.sceneStates.getValue(mode),
                0f
            )
        }
        assertEquals(expected.controls, restored.controls)
        val fresh = LightingLab().snapshot()
        assertFalse(fresh.sceneStates.getValue(Mode.DIFFUSE).contentEquals(restored.sceneStates.getValue(Mode.DIFFUSE)))
        assertFalse(
            fresh.sceneStates.getValue(Mode.NINE_CUBES).contentEquals(restored.sceneStates.getValue(Mode.NINE_CUBES))
        )
        controller.pause().stop().destroy()
    }

    /**
     * A Bundle as the app saved it up to 2026-12-24 (main 92bc890): each mode's controls one positional float array,
     * 21 floats (the options as indices) or the 18 of before the options. It restores as it did then.
     */
    @Test
    fun `a bundle saved the old way restores every mode's controls as before`() {
        val old = Bundle().apply {
            putString("lab4.mode", "PYRAMID")
            putFloatArray("lab4.scene.PYRAMID", floatArrayOf(0.6f, 1.4f, 1.4f))
            putFloatArray(
                "lab4.controls.PYRAMID",
                floatArrayOf(0.3f, 0.4f, 0.3f, 200f, 0.2f, 2f, 1f, 1f, 1f, 1f, 1f, 0.5f, 0f) +
                    floatArrayOf(1f, 0.25f, 0.45f, 0.9f, 0f) + floatArrayOf(1f, 1f, 1f)
            )
            putFloatArray(
                "lab4.controls.DIFFUSE",
                floatArrayOf(0.6f, 0.7f, 0.3f, 200f, 1f, 1f, 1f, 1f, 0f, 0f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f)
            )
            putFloatArray("lab4.controls.SPECULAR", floatArrayOf(1f, Float.NaN))
            putBoolean("lab4.probing", false)
            putDouble("lab4.ui.animationSeconds", 1.5)
        }
        val controller = Robolectric.buildActivity(MainActivity::class.java).setup(old)
        val view = controller.get().glView!!
        val lab = view.engine.lab
        val (pyramid, diffuse, specular) = view.onGlThread {
            val s = lab.scenes
            Triple(lab.scene.controls, s.getValue(Mode.DIFFUSE).controls, s.getValue(Mode.SPECULAR))
        }
        val on = LightingControls(
            ka = 0.3f, kd = 0.4f, ks = 0.3f, shininess = 200f, kq = 0.2f, intensity = 2f,
            ambientOn = true, diffuseOn = true, specularOn = true, attenuationOn = true,
            lightColor = Vector3f(1f, 0.5f, 0f), surfaceColor = Vector3f(0.25f, 0.45f, 0.9f),
            options = ModelChoices.of(ReflectionModel.BLINN_PHONG, ShadingRate.PER_VERTEX, AmbientPlacement.OUTSIDE_F)
        )
        assertEquals(Mode.PYRAMID, view.onGlThread { lab.mode })
        assertEquals(on, pyramid)
        val dimmedOff = LightingControls(
            ka = 0.6f, kd = 0.7f, ks = 0.3f, shininess = 200f, kq = 1f, intensity = 1f,
            ambientOn = true, diffuseOn = true, specularOn = false, attenuationOn = false
        )
        assertEquals("18 floats: the options at their defaults", dimmedOff, diffuse)
        assertEquals("a broken array: the mode's defaults", specular.defaultControls, specular.controls)
        controller.pause().stop().destroy()
    }

    @Test
    fun `a bundle without our keys restores nothing`() {
        assertEquals(null, LabStateBundle.read(android.os.Bundle()))
        assertEquals(null, LabStateBundle.read(android.os.Bundle().apply { putString("lab4.mode", "NO_SUCH_MODE") }))
    }
}
