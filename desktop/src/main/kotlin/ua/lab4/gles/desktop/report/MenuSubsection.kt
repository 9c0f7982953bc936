package ua.lab4.gles.desktop.report

import java.io.File
import javax.imageio.ImageIO
import ua.lab4.gles.desktop.report.ScreenSet.ScreenKind

/**
 * Subsection 3.1, the open menu: the student's own menu screenshot, else the app's menu items (from its strings
 * under [root]) drawn over the committed Diffuse screen, never over a student's. Nothing when neither exists.
 */
object MenuSubsection {
    fun write(out: FigureWriter, facts: FigureFacts, screens: ScreenSet, root: File) {
        val source = facts.screens.files.firstOrNull()
        val picture = if (facts.screens.own && source != null) {
            out.place(source, "menu")
        } else {
            val under = screens.committed(ScreenKind.DIFFUSE).firstOrNull() ?: return
            val image = ImageIO.read(under)
            val items = MenuOverlay.items(root, out.language)
            out.place(MenuOverlay.draw(image, items, 0, image.width / PHONE_WIDTH_DP), "menu")
        }
        val n = out.numbers.nextFigure("menu")
        val uk = out.uk
        out.subsection(
            "3.1 ${if (uk) "Меню вибору режиму" else "The mode menu"}",
            if (uk) {
                "Меню (кнопка «⋮» праворуч угорі) має чотири пункти режимів – Diffuse lighting, Specular lighting, " +
                    "Pyramid, Nine Cubes – і перемикач зонда; вибраний режим позначено (рисунок $n)."
            } else {
                "The menu (the «⋮» button at the top right) has the four modes – Diffuse lighting, Specular " +
                    "lighting, Pyramid, Nine Cubes – and the probe switch; the shown mode is checked (figure $n)."
            }
        )
        val caption = if (uk) "Відкрите меню застосунку" else "The app's menu, open"
        out.figure(picture, n, caption + facts.captionNote(out.texts))
    }

    /** The composed screens are 411 dp wide. */
    private const val PHONE_WIDTH_DP = 411f
}
