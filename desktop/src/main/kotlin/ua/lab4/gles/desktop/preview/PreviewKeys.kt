package ua.lab4.gles.desktop.preview

import org.lwjgl.glfw.GLFW.GLFW_KEY_ESCAPE
import org.lwjgl.glfw.GLFW.GLFW_PRESS
import org.lwjgl.glfw.GLFW.glfwSetKeyCallback
import org.lwjgl.glfw.GLFW.glfwSetWindowShouldClose
import org.lwjgl.glfw.GLFW.glfwSetWindowTitle
import ua.lab4.gles.engine.lighting.FormulaText
import ua.lab4.gles.engine.scene.LightingLab

/**
 * The preview's keyboard: Esc closes the [window], the mode keys ([ModeKeys]) pick a mode, the workbench keys
 * ([WorkbenchKeys], [LightKeys]) change the current scene (each change printed with the formula and, with several
 * lights, how many and which is selected). A key first ends the drag in progress ([endDrag]); the window title
 * follows ([PreviewTitle]), also when a drag selects another light ([afterFrame]). GLFW callbacks run on the main
 * thread, which is the GL thread here.
 */
class PreviewKeys(private val window: Long, private val lab: LightingLab, private val endDrag: () -> Unit) {
    fun install() {
        updateTitle()
        glfwSetKeyCallback(window) { _, key, _, action, _ -> if (action == GLFW_PRESS) press(key) }
    }

    private fun press(key: Int) {
        if (key == GLFW_KEY_ESCAPE) {
            glfwSetWindowShouldClose(window, true)
            return
        }
        endDrag()
        val mode = ModeKeys.mode(key)
        if (mode != null) {
            lab.select(mode)
        } else {
            val change = WorkbenchKeys.apply(lab, key) ?: return
            val lights = LightKeys.state(lab)?.let { " ($it)" } ?: ""
            val formula = FormulaText.of(lab.scene.controls, lab.scene.lightCount)
            println("${lab.mode.title}: $change$lights\n$formula")
            System.out.flush()
        }
        updateTitle()
    }

    /** The lights' count and selection the title shows (a drag selects the light it moves). */
    private var titledLights = -1
    private var titledSelection = -1

    /** After each frame: retitles the window when a drag selected another light (no allocation otherwise). */
    fun afterFrame() {
        if (lab.scene.lightCount != titledLights || lab.scene.selectedLight != titledSelection) updateTitle()
    }

    fun updateTitle() {
        titledLights = lab.scene.lightCount
        titledSelection = lab.scene.selectedLight
        glfwSetWindowTitle(window, PreviewTitle.of(lab))
    }
}
