package ua.lab4.gles.app

import android.opengl.GLSurfaceView
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertNotNull
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import ua.lab4.gles.R
import ua.lab4.gles.app.screen.ModeUi
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.engine.lighting.FormulaText
import ua.lab4.gles.engine.scene.Mode

@RunWith(RobolectricTestRunner::class)
class MenuTest {
    private fun started() = Robolectric.buildActivity(MainActivity::class.java).setup()

    private fun titles(activity: MainActivity): List<String> {
        val menu = shadowOf(activity).optionsMenu
        assertNotNull("options menu was created", menu)
        return (0 until menu.size()).map { menu.getItem(it).title.toString() }
    }

    /** The assignment's names of the four modes, which the menu and the toolbar show literally in every language. */
    private val assignmentNames = listOf("Diffuse lighting", "Specular lighting", "Pyramid", "Nine Cubes")

    /** Picks each mode from the menu and returns the toolbar's title after each pick. */
    private fun toolbarTitles(activity: MainActivity): List<String> = ModeUi.entries.map { ui ->
        assertTrue(shadowOf(activity).clickMenuItem(ui.menuId))
        activity.screen.toolbar.title.toString()
    }

    @Test
    fun `the four modes first, under the assignment's names, then the probe, the workbench and the shot, in English`() {
        started().use { c ->
            assertEquals(
                assignmentNames + listOf("Probe", "Workbench", "Shot for the report", "Check this device"),
                titles(c.get())
            )
            assertEquals(assignmentNames, toolbarTitles(c.get()))
        }
    }

    @Test
    @Config(qualifiers = "uk")
    fun `in Ukrainian the modes keep the assignment's names, the rest and the overlay are translated`() {
        started().use { c ->
            assertEquals(
                assignmentNames + listOf("Зонд", "Параметри", "Знімок для звіту", "Перевірити пристрій"),
                titles(c.get())
            )
            val hint = c.get().screen.hint.text.toString()
            assertTrue(hint, hint.startsWith("Cres = F(D)·(0.30·Ca·Cp + 0.70·cosθ·C·Cp)"))
            assertTrue(hint, hint.contains("Рух пальцем: перемістити світло"))
            assertEquals(assignmentNames, toolbarTitles(c.get()))
        }
    }

    @Test
    fun `selecting an item switches the scene, the checked item and the render mode`() {
        started().use { c ->
            val activity = c.get()
            val view = activity.glView!!
            val menu = shadowOf(activity).optionsMenu
            assertTrue("Diffuse is checked at start", menu.findItem(R.id.mode_diffuse).isChecked)
            for (ui in ModeUi.entries) {
                assertTrue(shadowOf(activity).clickMenuItem(ui.menuId))
                assertEquals(ui.mode, activity.workbench!!.mode)
                assertEquals(ui.mode, view.onGlThread { view.engine.lab.mode })
                for (other in ModeUi.entries) {
                    assertEquals("${other.mode} checked?", other == ui, menu.findItem(other.menuId).isChecked)
                }
                val expected = if (ui.mode ==
                    Mode.PYRAMID
                ) {
                    GLSurfaceView.RENDERMODE_CONTINUOUSLY
                } else {
                    GLSurfaceView.RENDERMODE_WHEN_DIRTY
                }
                assertEquals("render mode of ${ui.mode}", expected, view.renderMode)
                assertEquals(
                    FormulaText.of(view.engine.lab.scenes.getValue(ui.mode).defaultControls) + "\n" +
                        activity.getString(ModeUi.gestureHint(view.engine.lab.scenes.getValue(ui.mode).traits.light)),
                    activity.screen.hint.text.toString()
                )
                assertEquals(activity.getString(ui.title), activity.title.toString())
            }
        }
    }

    @Test
    fun `the hint names the gestures of the mode`() {
        started().use { c ->
            val activity = c.get()
            assertTrue(activity.screen.hint.text.toString().contains("Drag: move the light"))
            shadowOf(activity).clickMenuItem(R.id.mode_nine_cubes)
            assertTrue(activity.screen.hint.text.toString().contains("fly forward/back"))
            assertFalse(activity.screen.hint.text.toString().contains("move the light"))
        }
    }
}
