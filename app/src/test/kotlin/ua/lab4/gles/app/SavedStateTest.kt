package ua.lab4.gles.app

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
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/** Rotation and process death (recreate) keep the mode, the lights and the camera. */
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
        val fresh = LightingLab().snapshot()
        assertFalse(fresh.sceneStates.getValue(Mode.DIFFUSE).contentEquals(restored.sceneStates.getValue(Mode.DIFFUSE)))
        assertFalse(
            fresh.sceneStates.getValue(Mode.NINE_CUBES).contentEquals(restored.sceneStates.getValue(Mode.NINE_CUBES))
        )
        controller.pause().stop().destroy()
    }

    @Test
    fun `a bundle without our keys restores nothing`() {
        assertEquals(null, LabStateBundle.read(android.os.Bundle()))
        assertEquals(null, LabStateBundle.read(android.os.Bundle().apply { putString("lab4.mode", "NO_SUCH_MODE") }))
    }
}
