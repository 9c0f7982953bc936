package ua.lab4.gles.desktop.report

import ua.lab4.gles.engine.scene.Mode

/**
 * The words of a mode's figure in the report's language, the report's one per-mode table of them: the paragraph
 * before it ([lead]: what the mode shows, the figure's number and the mode's formula) and its caption ([caption]:
 * the mode's name, with the Pyramid's moments or Nine Cubes' «before and after» when several screens are shown).
 */
object ModeTexts {
    /** The lead of [mode]'s figure number [figure] of [count] screens; [formula] its formula's number, if any. */
    fun lead(mode: Mode, uk: Boolean, figure: Int, formula: Int?, count: Int): String {
        val f = formula?.let { if (uk) ", формула ($it)" else ", formula ($it)" } ?: ""
        return when (mode) {
            Mode.DIFFUSE -> if (uk) {
                "Чотирикутник під яскравим точковим джерелом світла: фонова й дифузна складові, освітленість " +
                    "спадає з квадратом відстані (рисунок $figure$f). Дотик і рух пальця переносять джерело."
            } else {
                "A quad under a bright point light: ambient and diffuse terms, dimming with the squared distance " +
                    "(figure $figure$f). Touching and dragging moves the light."
            }

            Mode.SPECULAR -> if (uk) {
                "Чотирикутник і джерело світла над ним: фонова й дзеркальна складові, освітлення не залежить від " +
                    "відстані (рисунок $figure$f); відблиск має колір світла."
            } else {
                "A quad with the light above it: ambient and specular terms, the same at any distance (figure " +
                    "$figure$f); the highlight has the light's colour."
            }

            Mode.PYRAMID -> if (uk) {
                val moving = if (count > 1) "Знімки в різні моменти обертання показують, як відблиск" else "Відблиск"
                "Піраміда безперервно обертається над шаховим полем (RENDERMODE_CONTINUOUSLY); усі три складові та " +
                    "F(D). $moving переміщується гранями (рисунок $figure$f)."
            } else {
                val moving = if (count > 1) "Shots at different moments show the highlight" else "The highlight"
                "The pyramid turns over the chessboard without stopping (RENDERMODE_CONTINUOUSLY); all three terms " +
                    "and F(D). $moving moving over its faces (figure $figure$f)."
            }

            Mode.NINE_CUBES -> if (uk) {
                "Решітка з 27 кубів; джерело світла в камері, окремо не показане. Рух пальцем – політ: уперед-назад, " +
                    "повороти, нахил; близькі куби яскраві, далекі йдуть у темряву (рисунок $figure$f" +
                    "${if (count > 1) ": до і після польоту" else ""})."
            } else {
                "A grid of 27 cubes; the light is at the camera and not drawn. Dragging flies: forward and back, " +
                    "turns, pitch; near cubes are bright, far ones fade into the dark (figure $figure$f" +
                    "${if (count > 1) ": before and after a flight" else ""})."
            }
        }
    }

    /**
     * The caption of [mode]'s figure, without the note on where its pictures come from: the mode's name, and with
     * several screens what tells them apart (an exhaustive `when`, beside [lead]'s: a new mode chooses its words here).
     */
    fun caption(mode: Mode, facts: FigureFacts, texts: ReportTexts, language: ReportLanguage): String {
        val name = texts.modes.getValue(mode).substringBefore(" (")
        val files = facts.screens.files
        val times = facts.specs.mapNotNull { it?.time }
        val several = files.size > 1
        return when (mode) {
            Mode.DIFFUSE, Mode.SPECULAR -> name

            Mode.PYRAMID -> if (several && times.size == files.size) {
                "$name: t = " + times.joinToString("; ") { language.number(it, 1) } + " ${texts.seconds}"
            } else {
                name
            }

            Mode.NINE_CUBES -> when {
                !several -> name
                language == ReportLanguage.UK -> "$name: до і після польоту"
                else -> "$name: before and after a flight"
            }
        }
    }
}
